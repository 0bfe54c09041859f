// SHA-256 of input files, recorded in run.json so a result can be traced to its exact data.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ewhflex {

// SHA-256 of bytes given piece by piece (a file streamed to disk, never held whole).
class Sha256 {
  public:
    void update(std::string_view bytes);
    std::string hex();  // ends the hash; call once

  private:
    void compress_buffer();
    std::array<std::uint32_t, 8> h_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    std::array<unsigned char, 64> block_{};
    std::size_t used_ = 0;      // bytes in block_
    std::uint64_t length_ = 0;  // bytes hashed
};

std::string sha256_hex(std::string_view bytes);
std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace ewhflex
