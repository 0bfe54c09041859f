// The tidy tables of dispatches and products (docs/model.md §20-§21), written only when the
// scenario has a [dispatch] table.
#pragma once

#include <string>
#include <vector>

#include "column_info.hpp"
#include "model_run.hpp"

namespace ewhflex {

struct Scenario;

// The columns of dispatch.csv, dispatch_minutes.csv and products.csv, declared in
// dispatch_tables.cpp.
const std::vector<ColumnInfo>& dispatch_column_infos();
const std::vector<ColumnInfo>& dispatch_minutes_column_infos();
const std::vector<ColumnInfo>& products_column_infos();
// Their data rows (without the header).
std::string dispatch_rows(const Scenario& s, const ModelRun& r);
std::string dispatch_minute_rows(const Scenario& s, const ModelRun& r);
std::string product_rows(const Scenario& s, const Inputs& in, const ModelRun& r);

}  // namespace ewhflex
