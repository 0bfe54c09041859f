// SHA-256 of input files, recorded in run.json so a result can be traced to its exact data.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace ewhflex {

std::string sha256_hex(std::string_view bytes);
std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace ewhflex
