// The tidy tables of the virtual battery (docs/model.md §22): battery.csv, every run's, and
// battery_check.csv, the battery's flat bids beside the simulated firm MW of the dispatches.
#pragma once

#include <string>

#include "model_run.hpp"
#include "scenario.hpp"

namespace ewhflex {

// The data rows; their columns are in output_tables.cpp.
std::string battery_rows(const Scenario& s, const ModelRun& r);
std::string battery_check_rows(const Scenario& s, const ModelRun& r);

}  // namespace ewhflex
