// The tidy tables of activation events (docs/model.md, "Activation events"), written only
// when the scenario has an [activation] table.
#pragma once

#include <string>
#include <vector>

#include "column_info.hpp"
#include "model_run.hpp"

namespace ewhflex {

struct Scenario;

// The columns of events.csv and activation.csv, declared in event_tables.cpp.
const std::vector<ColumnInfo>& events_column_infos();
const std::vector<ColumnInfo>& activation_column_infos();
// Their data rows (without the header).
std::string events_rows(const Scenario& s, const ModelRun& r);
std::string activation_rows(const Scenario& s, const ModelRun& r);

}  // namespace ewhflex
