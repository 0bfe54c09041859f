#include "data_location.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <optional>
#include <vector>

#include "input_error.hpp"

namespace ewhflex {
namespace {

namespace fs = std::filesystem;

// A folder holds the data when it has the default scenario's tables.
bool holds_data(const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "ewh_classes.csv", ec) &&
           fs::is_regular_file(dir / "scenarios" / "paper.toml", ec);
}

// The running executable's folder, from /proc/self/exe (Linux), so that a copy of the
// program in any prefix finds the files installed beside it.
std::optional<fs::path> executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return std::nullopt;
    return exe.parent_path();
}

std::optional<fs::path> from_environment(const char* name) {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') return std::nullopt;
    return fs::path(value);
}

fs::path& option_dir() {
    static fs::path dir;
    return dir;
}

}  // namespace

Location find_data_dir() {
    if (!option_dir().empty()) {
        if (!holds_data(option_dir()))
            throw InputError("--data-dir", 0, 0,
                             "'" + option_dir().string() +
                                 "' holds no ewhflex data (expected ewh_classes.csv and "
                                 "scenarios/paper.toml in it)");
        return {option_dir(), "--data-dir"};
    }
    if (const auto env = from_environment("EWHFLEX_DATA_DIR")) {
        if (!holds_data(*env))
            throw InputError("EWHFLEX_DATA_DIR", 0, 0,
                             "'" + env->string() +
                                 "' holds no ewhflex data (expected ewh_classes.csv and "
                                 "scenarios/paper.toml in it)");
        return {*env, "EWHFLEX_DATA_DIR"};
    }
    std::vector<Location> tried;
    std::vector<std::string> looked{"--data-dir", "EWHFLEX_DATA_DIR"};
    if (const auto bin = executable_dir()) {
        tried = {{(*bin / EWHFLEX_INSTALL_DATA_REL).lexically_normal(), "installed"},
                 {(*bin / ".." / "data").lexically_normal(), "build tree"}};
        for (const Location& candidate : tried)
            if (holds_data(candidate.path)) return candidate;
    }
    for (const Location& candidate : tried) looked.push_back(candidate.path.string());
    throw InputError("data folder", 0, 0,
                     "not found (looked in " + fmt::format("{}", fmt::join(looked, ", ")) +
                         "); pass --data-dir DIR or set EWHFLEX_DATA_DIR");
}

void set_data_dir_option(const std::filesystem::path& dir) {
    option_dir() = dir;
}

const Location& data_dir() {
    static const Location found = find_data_dir();
    return found;
}

Location plotter_script() {
    if (const auto env = from_environment("EWHFLEX_PLOTTER")) return {*env, "EWHFLEX_PLOTTER"};
    const auto bin = executable_dir();
    if (!bin) return {{}, "not found (/proc/self/exe unreadable)"};
    const Location candidates[] = {
        {(*bin / EWHFLEX_INSTALL_LIBEXEC_REL / "plot.py").lexically_normal(), "installed"},
        {(*bin / ".." / "plot.py").lexically_normal(), "build tree"}};
    std::error_code ec;
    for (const Location& candidate : candidates)
        if (fs::is_regular_file(candidate.path, ec)) return candidate;
    return {{},
            "not found (looked in " + candidates[0].path.string() + ", " +
                candidates[1].path.string() + ")"};
}

}  // namespace ewhflex
