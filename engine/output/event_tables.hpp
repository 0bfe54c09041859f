// The tidy tables of activation events (docs/model.md, "Activation events"), written only
// when the scenario has an [activation] table.
#pragma once

#include <string>

#include "model_run.hpp"
#include "scenario.hpp"

namespace ewhflex {

// The data rows of events.csv and activation.csv; their columns are in output_tables.cpp.
std::string events_rows(const Scenario& s, const ModelRun& r);
std::string activation_rows(const Scenario& s, const ModelRun& r);

}  // namespace ewhflex
