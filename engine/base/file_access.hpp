// Reading input files so that every failure says what it is: a missing file, a dangling
// symbolic link, a symbolic-link loop, a permission problem, an over-long path, a folder, a
// FIFO or a device where a regular file is expected, a read error.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace ewhflex {

// Input files larger than this are refused before they are read (documented in
// docs/robustness.md); the largest shipped table is about 60 kB.
inline constexpr std::uintmax_t MAX_INPUT_BYTES = std::uintmax_t(1) << 30;

// Why `path` cannot be read as a regular file, in words ("not found", "is a FIFO (named
// pipe), expected a regular file", ...), or nothing when it can.
std::optional<std::string> regular_file_problem(const std::filesystem::path& path);

// The whole content of a regular file. Throws InputError naming the path and the problem.
std::string read_file(const std::filesystem::path& path);

}  // namespace ewhflex
