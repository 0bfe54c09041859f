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

namespace ewhflex {

// A sweep may have at most this many cases; a larger one is refused before it is expanded
// (documented in docs/robustness.md).
inline constexpr std::uint64_t MAX_SWEEP_CASES = 10000;

struct SweepCase {
    int index;  // 0-based, in Cartesian order (last axis fastest)
    // One label per axis: the value that runs (after the command-line overrides), shortest
    // round-trip numbers; data files as written in the sweep file.
    std::vector<std::string> values;
    Scenario scenario;
    // Shared by the cases whose data files have the same bytes, so that a sweep's memory does
    // not grow with its case count.
    std::shared_ptr<const Inputs> inputs;
    // SHA-256 of everything the case's results depend on: the engine version, every resolved
    // parameter (so the command-line overrides too) and the bytes of every input file.
    std::string fingerprint;
};

struct Sweep {
    std::filesystem::path file;
    std::vector<std::string> axes;  // dotted scenario keys, e.g. "room.cooled_share"
    std::vector<SweepCase> cases;
    std::string definition_sha256;              // of the axes and every case's fingerprint
    std::vector<std::filesystem::path> inputs;  // the sweep, its base scenario, every data file
    std::uint64_t estimated_output_bytes = 0;   // the case folders and the combined tables
};

// The number of cases of axes of these lengths (their product), or an InputError naming
// `file` when it exceeds MAX_SWEEP_CASES, checked at every step so that it cannot wrap
// around; exposed for the tests of the limit.
std::size_t count_cases(const std::vector<std::size_t>& lengths, const std::string& file);

// The case's axis values for messages: "run.months = 2, room.cooled_share = 0.5".
std::string case_values(const Sweep& sweep, const SweepCase& c);

// `adjust` applies command-line overrides to every case before validation.
Sweep load_sweep(const std::filesystem::path& file, const std::function<void(Scenario&)>& adjust);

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
