// Where the program finds its data folder (the default scenario and tables) and its plotter,
// with no path of the source tree compiled in. The data folder is, in this order: the
// --data-dir option, the environment variable EWHFLEX_DATA_DIR, the installed layout next to
// the executable (BIN/../share/ewhflex), the build tree's layout (BIN/../data, a link CMake
// makes to the source tree's data/). The plotter: EWHFLEX_PLOTTER, BIN/../libexec/ewhflex/
// plot.py, BIN/../plot.py (a link to tools/plot.py). HACKING.md describes both layouts.
#pragma once

#include <filesystem>
#include <string>

namespace ewhflex {

struct Location {
    std::filesystem::path path;
    std::string found_by;  // "--data-dir", "EWHFLEX_DATA_DIR", "installed", "build tree"
};

// The --data-dir option; call before the first data_dir(). An empty path means "not given".
void set_data_dir_option(const std::filesystem::path& dir);

// The data folder in use, found once. Throws InputError when the option or the environment
// names a folder without the data, or when no candidate holds it.
const Location& data_dir();

// The search data_dir() makes once, made again with the option and the environment as they
// are now (for the tests of the order and of what counts as a data folder).
Location find_data_dir();

// The plotting script; the path is empty (found_by says why) when none exists.
Location plotter_script();

}  // namespace ewhflex
