// The counter-based generator of docs/model.md §5: Random123's known-answer vectors for
// Philox4x32-10, philox() against r123 with key = {seed, stream}, and the uniform maps.
#include <Random123/philox.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "kernel_table.hpp"
#include "random_streams.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using Words = std::array<std::uint32_t, 4>;

Words r123_philox(Words c, std::array<std::uint32_t, 2> k) {
    const r123::Philox4x32::ctr_type ctr{{c[0], c[1], c[2], c[3]}};
    const r123::Philox4x32::key_type key{{k[0], k[1]}};
    const auto out = r123::Philox4x32{}(ctr, key);
    return {out[0], out[1], out[2], out[3]};
}

// Random123 tests/kat_vectors, philox4x32 with 10 rounds.
TEST(Philox, KnownAnswerVectors) {
    EXPECT_EQ(r123_philox({0, 0, 0, 0}, {0, 0}),
              (Words{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
    EXPECT_EQ(
        r123_philox({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}),
        (Words{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
    EXPECT_EQ(
        r123_philox({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}),
        (Words{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(Philox, EngineCallIsR123WithSeedAndStreamAsKey) {
    // philox(seed, stream, c0..c3): counter {c0, c1, c2, c3}, key {seed, stream}.
    EXPECT_EQ(philox(0, Stream(0), 0, 0, 0, 0),
              (PhiloxWords{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
    EXPECT_EQ(
        philox(0xa4093822, Stream(0x299f31d0), 0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344),
        (PhiloxWords{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
    std::mt19937 rng(2024);
    for (int i = 0; i < 20000; ++i) {
        const std::uint32_t seed = rng(), c0 = rng(), c1 = rng(), c2 = rng(), c3 = rng();
        const Stream stream = Stream(1 + rng() % 3);
        ASSERT_EQ(philox(seed, stream, c0, c1, c2, c3),
                  r123_philox({c0, c1, c2, c3}, {seed, std::uint32_t(stream)}))
            << "case " << i;
    }
}

TEST(Philox, StreamsHaveStableValues) {
    // Append-only enum: changing a value changes every result of that stream.
    EXPECT_EQ(std::uint32_t(Stream::Household), 1u);
    EXPECT_EQ(std::uint32_t(Stream::HeaterDraws), 2u);
    EXPECT_EQ(std::uint32_t(Stream::T0minDraws), 3u);
    // The type identity is FNV-1a of "zone/class" and does not depend on the run.
    std::uint32_t h = 2166136261u;
    for (unsigned char c : std::string("B/80l")) h = (h ^ c) * 16777619u;
    EXPECT_EQ(subaggregate_type_id("B", "80l"), h);
    EXPECT_NE(subaggregate_type_id("B", "80l"), subaggregate_type_id("C", "80l"));
    EXPECT_NE(subaggregate_type_id("B", "80l"), subaggregate_type_id("B", "50l"));
}

TEST(Philox, Uniform01IsInTheOpenUnitIntervalAndExact) {
    EXPECT_EQ(uniform01(0u), 0x1p-24f);
    EXPECT_EQ(uniform01(0xFFFFFFFFu), 1.0f - 0x1p-24f);
    EXPECT_EQ(uniform01(0x80000000u), 0.5f + 0x1p-24f);
    std::mt19937 rng(99);
    for (int i = 0; i < 100000; ++i) {
        const std::uint32_t x = rng();
        const float u = uniform01(x);
        ASSERT_GT(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        ASSERT_EQ(double(u), double((x >> 8) | 1u) * 0x1p-24);  // r123::u01fixedpt<float>
        const double ud = uniform01_double(x);
        ASSERT_GT(ud, 0.0);
        ASSERT_LT(ud, 1.0);
    }
    EXPECT_GT(uniform01_double(0u), 0.0);
    EXPECT_LT(uniform01_double(0xFFFFFFFFu), 1.0);
}

TEST(Philox, UniformBelowIsInRangeAndEven) {
    for (int n : {1, 2, 10, 60, 1000, 1 << 20, 2147483647}) {
        EXPECT_EQ(uniform_below(0u, n), 0);
        EXPECT_EQ(uniform_below(0xFFFFFFFFu, n), n - 1);
        std::mt19937 rng{std::uint32_t(n)};
        for (int i = 0; i < 10000; ++i) {
            const int v = uniform_below(rng(), n);
            ASSERT_GE(v, 0);
            ASSERT_LT(v, n);
        }
    }
    // Exactly floor(x n / 2^32): each of the 10 values takes 2^32/10 words (+-1).
    for (int k = 0; k < 10; ++k) {
        const std::uint64_t first =
            (std::uint64_t(k) << 32) / 10 + ((std::uint64_t(k) << 32) % 10 != 0);
        EXPECT_EQ(uniform_below(std::uint32_t(first), 10), k);
        if (first > 0) {
            EXPECT_EQ(uniform_below(std::uint32_t(first - 1), 10), k - 1);
        }
    }
}

// The kernels' vectorised generator: counters {c0, c1[i], c2, c3[i]}, key {k0, k1}, word w
// of counter i at out[w * stride + i]; the same words as philox() for every kernel.
class PhiloxBatchKernel : public test::KernelTest {};

TEST_P(PhiloxBatchKernel, MatchesScalarPhilox) {
    const kernels::Kernel& k = kernel();
    std::mt19937 rng(31337);
    for (int count : {kernels::PHILOX_BATCH_ALIGN, 64, 128 + kernels::PHILOX_BATCH_ALIGN, 1024}) {
        std::vector<std::uint32_t> c1(static_cast<std::size_t>(count)),
            c3(static_cast<std::size_t>(count));
        for (auto& x : c1) x = rng();
        for (auto& x : c3) x = rng();
        const std::uint32_t k0 = rng(), k1 = 1 + rng() % 3, c0 = rng(), c2 = rng();
        const int stride = count + 3;  // a stride other than count
        std::vector<std::uint32_t> out(std::size_t(4 * stride), 0xABABABABu);
        k.philox_batch({k0, k1, c0, c2, c1.data(), c3.data(), count, out.data(), stride});
        for (int i = 0; i < count; ++i) {
            const PhiloxWords want =
                philox(k0, Stream(k1), c0, c1[std::size_t(i)], c2, c3[std::size_t(i)]);
            for (int w = 0; w < 4; ++w)
                ASSERT_EQ(out[std::size_t(w * stride + i)], want[std::size_t(w)])
                    << k.name << ": counter " << i << " of " << count << ", word " << w;
        }
        // Nothing written between the word rows.
        for (int w = 0; w < 4; ++w)
            for (int i = count; i < stride; ++i)
                EXPECT_EQ(out[std::size_t(w * stride + i)], 0xABABABABu);
    }
    // Known answer through the batch path.
    std::vector<std::uint32_t> c1(kernels::PHILOX_BATCH_ALIGN, 0),
        c3(kernels::PHILOX_BATCH_ALIGN, 0);
    std::vector<std::uint32_t> out(4 * kernels::PHILOX_BATCH_ALIGN);
    k.philox_batch({0, 0, 0, 0, c1.data(), c3.data(), kernels::PHILOX_BATCH_ALIGN, out.data(),
                    kernels::PHILOX_BATCH_ALIGN});
    EXPECT_EQ(out[0], 0x6627e8d5u);
    EXPECT_EQ(out[std::size_t(kernels::PHILOX_BATCH_ALIGN)], 0xe169c58du);
    EXPECT_EQ(out[std::size_t(2 * kernels::PHILOX_BATCH_ALIGN)], 0xbc57ac4cu);
    EXPECT_EQ(out[std::size_t(3 * kernels::PHILOX_BATCH_ALIGN)], 0x9b00dbd8u);
}

INSTANTIATE_TEST_SUITE_P(Kernels, PhiloxBatchKernel, test::every_kernel(), test::kernel_name);

}  // namespace
}  // namespace ewhflex
