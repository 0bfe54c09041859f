// The tidy tables and the run record of a model run, as text.
#pragma once

#include <string>
#include <vector>

#include "column_info.hpp"
#include "inputs.hpp"
#include "model_run.hpp"

namespace ewhflex {

struct Scenario;

struct RunInfo {
    int threads;            // the worker threads that could run: min(requested, the machine's)
    int threads_requested;  // --threads, or the machine's when not given
    std::string kernel;
    double wall_seconds;
    int ranks = 1;  // processes the simulations were spread over (cluster.hpp)
};

// The columns of the tables, each declared once in result_tables.cpp with its accessor.
const std::vector<ColumnInfo>& profiles_column_infos();
const std::vector<ColumnInfo>& flexibility_column_infos();
const std::vector<ColumnInfo>& subaggregates_column_infos();
const std::vector<ColumnInfo>& energy_column_infos();
// The data rows of the tables (without the header); their file names are in output_tables.cpp.
std::string profiles_rows(const Scenario& s, const ModelRun& r);
std::string flexibility_rows(const Scenario& s, const ModelRun& r);
std::string subaggregates_rows(const Scenario& s, const Inputs& in, const ModelRun& r);
std::string energy_rows(const Scenario& s, const Inputs& in, const ModelRun& r);
// Every resolved parameter of the scenario (data paths included), as compact JSON.
std::string resolved_parameters_json(const Scenario& s);
// SHA-256 of everything a run's results depend on: the engine version, every resolved
// parameter and the bytes of every input file (recorded in the output folder's manifest).
std::string run_fingerprint(const Scenario& s, const Inputs& in);
// version, every resolved parameter, kernel, threads, wall time, input checksums
std::string run_json(const Scenario& s, const Inputs& in, const ModelRun& r, const RunInfo& info);
// A few lines per area and month for the terminal.
std::string run_summary(const Scenario& s, const ModelRun& r);

}  // namespace ewhflex
