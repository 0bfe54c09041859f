// Draws the figures of an output folder with tools/plot.py, started directly (posix_spawn with
// an argument vector: no shell sees the paths) by the Python interpreter found when the
// project was configured.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ewhflex {

// plot.py's exit status when matplotlib cannot be imported.
inline constexpr int PLOT_EXIT_NO_MATPLOTLIB = 3;

// Figures are a convenience on top of the tables: a failure is a warning on stderr that says
// what failed (no interpreter, no matplotlib, plot.py's own error, a crash), never a failed
// run. Returns whether the figures were drawn.
bool draw_figures(const std::filesystem::path& script, const std::filesystem::path& dir, bool quiet,
                  const std::vector<std::string>& options = {});

}  // namespace ewhflex
