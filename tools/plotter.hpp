// Draws the figures of an output folder with tools/plot.py, started directly (posix_spawn with
// an argument vector: no shell sees the paths) by the Python interpreter found when the
// project was configured.
//
// The plotter is started before the simulation and waits: importing matplotlib and warming
// its caches (about half a second of one core) then overlaps the simulation instead of
// following it, and only the drawing itself is left once the tables are written
// (docs/python.md, "Measured").
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ewhflex {

// plot.py's exit status when matplotlib cannot be imported.
inline constexpr int PLOT_EXIT_NO_MATPLOTLIB = 3;

// The figures are part of what a run was asked for (unless --no-plots): what can be checked
// before the simulation is (no plotter, no interpreter: an InputError from the constructor),
// and a failure while drawing is the run's error, returned by draw() with what failed (no
// matplotlib, plot.py's own error with its message, a crash), never a warning after success.
struct FigureFailure {
    std::string problem;  // one line, e.g. "plot.py failed with exit status 5: ..."
    bool environment;     // fixable by the user (matplotlib missing): exit 2, else exit 1
};

class FigureDrawer {
  public:
    // Starts `script` (empty: no plotter was found; `missing` says why) on `dir`, waiting.
    // Under `quiet` the plotter's stderr is kept aside and shown only if it fails.
    FigureDrawer(const std::filesystem::path& script, const std::string& missing,
                 const std::filesystem::path& dir, bool quiet, std::vector<std::string> options);
    // Not drawn (an error ended the run): the waiting plotter is told to exit and reaped.
    ~FigureDrawer();
    FigureDrawer(const FigureDrawer&) = delete;
    FigureDrawer& operator=(const FigureDrawer&) = delete;

    // The folder is complete: draw it with `workers` processes; nothing when it was drawn.
    std::optional<FigureFailure> draw(int workers);

  private:
    int wait_for_exit();
    std::string kept_messages() const;

    std::string script_;
    pid_t pid_ = -1;
    int control_ = -1;   // our end of the plotter's standard input
    int kept_err_ = -1;  // under quiet: an unlinked file holding the plotter's stderr
};

// Refuses, before the simulation, a figures folder of `dir` that cannot be written: a file
// or another non-folder named `figures`, or a folder without write permission.
void refuse_unwritable_figures_folder(const std::filesystem::path& dir);

}  // namespace ewhflex
