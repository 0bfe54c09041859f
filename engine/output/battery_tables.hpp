// The tidy tables of the virtual battery (docs/model.md §22): battery.csv, every run's, and
// battery_check.csv, the battery's flat bids beside the simulated firm MW of the dispatches.
#pragma once

#include <string>
#include <vector>

#include "column_info.hpp"
#include "model_run.hpp"

namespace ewhflex {

struct Scenario;

// The columns of battery.csv and battery_check.csv, declared in battery_tables.cpp.
const std::vector<ColumnInfo>& battery_column_infos();
const std::vector<ColumnInfo>& battery_check_column_infos();
// Their data rows (without the header).
std::string battery_rows(const Scenario& s, const ModelRun& r);
std::string battery_check_rows(const Scenario& s, const ModelRun& r);

}  // namespace ewhflex
