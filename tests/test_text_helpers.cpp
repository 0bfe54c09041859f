// The small text helpers every message and record goes through: SHA-256 against the known
// answers of FIPS 180-4, and the "file:line:column: message" form of InputError.
#include <gtest/gtest.h>

#include <string>

#include "input_error.hpp"
#include "sha256.hpp"

namespace ewhflex {
namespace {

TEST(Sha256, KnownAnswers) {
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex("abc"),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    // Two blocks: the padding spills into a second one.
    EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(InputErrorFormat, FileLineColumnMessage) {
    EXPECT_STREQ(InputError("f.csv", 1, 2, "bad").what(), "f.csv:1:2: bad");
    EXPECT_STREQ(InputError("f.csv", 7, 0, "bad").what(), "f.csv:7: bad");
    EXPECT_STREQ(InputError("f.csv", 0, 3, "bad").what(), "f.csv: bad");
    EXPECT_STREQ(InputError("", 0, 0, "bad").what(), "bad");
}

}  // namespace
}  // namespace ewhflex
