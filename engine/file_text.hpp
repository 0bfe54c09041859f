// The one way a whole file is read into memory (CSV tables, checksums, sweep folders, tests).
#pragma once

#include <filesystem>
#include <string>

namespace ewhflex {

// The file's bytes, unchanged. Throws InputError naming the file when it cannot be opened.
std::string read_file(const std::filesystem::path& path);

}  // namespace ewhflex
