// The tidy tables of dispatches and products (docs/model.md §20-§21), written only when the
// scenario has a [dispatch] table.
#pragma once

#include <string>

#include "model_run.hpp"
#include "scenario.hpp"

namespace ewhflex {

// The data rows of dispatch.csv, dispatch_minutes.csv and products.csv; their columns are in
// output_tables.cpp.
std::string dispatch_rows(const Scenario& s, const ModelRun& r);
std::string dispatch_minute_rows(const Scenario& s, const ModelRun& r);
std::string product_rows(const Scenario& s, const Inputs& in, const ModelRun& r);

}  // namespace ewhflex
