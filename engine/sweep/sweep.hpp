// A sweep: a base scenario, overrides for every case and axes whose Cartesian product makes
// the cases. Each finished case is written atomically into DIR/cases/NNNN/, so an interrupted
// sweep rerun with the same command skips what is done and ends with the same bytes. Under
// mpirun the cases are handed out over the ranks (sweep_schedule.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "inputs.hpp"
#include "kernel_table.hpp"
#include "scenario.hpp"
#include "scenario_override.hpp"

namespace ewhflex {

// A sweep may have at most this many cases; a larger one is refused before any case is built
// (documented in docs/robustness.md).
inline constexpr std::uint64_t MAX_SWEEP_CASES = 10000;

// One case, built from the sweep's plan when it is needed and dropped after (Sweep::build).
struct SweepCase {
    int index;  // 0-based, in Cartesian order (last axis fastest)
    // One label per axis: the value that runs (after the command-line overrides), shortest
    // round-trip numbers; data files as written in the sweep file.
    std::vector<std::string> values;
    Scenario scenario;
    // Shared by the cases that read the same data files (inputs_key), read once.
    std::shared_ptr<const Inputs> inputs;
    // SHA-256 of everything the case's results depend on: the engine version, every resolved
    // parameter (so the command-line overrides too) and the bytes of every input file.
    std::string fingerprint;
};

// A sweep holds what builds its cases (the base scenario's text, the [set] overrides, the
// axis values and the inputs read for them), never the cases themselves: its memory grows with
// the axes' lengths and the distinct data files, not with the number of cases
// (docs/performance.md, "Sweeps at scale").
class Sweep {
  public:
    std::filesystem::path file;
    std::vector<std::string> axes;              // dotted scenario keys, e.g. "room.cooled_share"
    std::string definition_sha256;              // of the axes and every case's fingerprint
    std::vector<std::filesystem::path> inputs;  // the sweep, its base scenario, every data file
    std::uint64_t estimated_output_bytes = 0;   // the case folders and the combined tables

    std::size_t size() const { return cases_; }  // the number of cases

    // Case `index` (< size()), built anew: the same case every time, since load_sweep() has
    // built and checked each one and read the data files they name. Safe to call from several
    // threads at once.
    SweepCase build(std::size_t index) const;

  private:
    struct Plan;
    friend Sweep load_sweep(const std::filesystem::path&, const std::vector<ScenarioOverride>&,
                            const std::function<void(const SweepCase&)>&);
    std::shared_ptr<const Plan> plan_;
    std::size_t cases_ = 0;
};

// The number of cases of axes of these lengths (their product), or an InputError naming
// `file` when it exceeds MAX_SWEEP_CASES, checked at every step so that it cannot wrap
// around; exposed for the tests of the limit.
std::size_t count_cases(const std::vector<std::size_t>& lengths, const std::string& file);

// The case's axis values for messages: "run.months = 2, room.cooled_share = 0.5".
std::string case_values(const Sweep& sweep, const SweepCase& c);

// `every_case` overrides every case after [set] and the axes (--heaters, Python's heaters=).
// Every case is built and checked (and shown to `checked`, when set) before this returns, so
// that a bad case is refused before anything is simulated; none is kept.
Sweep load_sweep(const std::filesystem::path& file, const std::vector<ScenarioOverride>& every_case,
                 const std::function<void(const SweepCase&)>& checked = {});

struct SweepProgress {
    // Under mpirun called on rank 0 only, for the cases of every rank.
    std::function<void(const SweepCase&, bool skipped, int done, int total)> on_case_done;
    // Sub-aggregate simulations finished within a case this rank runs.
    std::function<void(const SweepCase&, int done, int total)> on_simulation_done;
    // When set, polled between heater blocks: the running case stops with Cancelled
    // (cancel.hpp) and is not written; finished cases stay.
    const std::atomic<bool>* cancel = nullptr;
};

// Runs the cases not yet finished in `out_dir` and assembles the combined tables. Throws
// InputError if out_dir holds the results of a different sweep definition. Under mpirun every
// rank calls it; rank 0 owns the folder, checks it and writes the combined tables, and every
// rank writes the case folders it runs (so `out_dir` must be on a file system they share).
// Returns the names of the files rank 0 wrote into `out_dir` itself (manifest.json last;
// empty on the other ranks); each case's files are in cases/NNNN/.
std::vector<std::string> run_sweep(const Sweep& sweep, const std::filesystem::path& out_dir,
                                   const kernels::Kernel& kernel, int threads,
                                   const SweepProgress& progress);

}  // namespace ewhflex
