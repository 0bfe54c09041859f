// The batteries of a run read back from its battery.csv (docs/model.md §22), per area and
// month: the rows of a table assembled into one Battery per area-month with every hour once,
// whether they come from a run folder (the CLI's `ewhflex battery`) or from a DataFrame (the
// Python package's battery_flat_bid).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "battery.hpp"

namespace ewhflex {

// One row of battery.csv: an hour of an area-month's battery.
struct BatteryRow {
    std::string area;
    int month = 0;
    int hour = 0;
    BatteryHour values;
    double alpha_per_h = 0.0;
};

struct AreaMonthBattery {
    std::string area;
    int month = 0;
    Battery battery;
};

// Throws for row `index` of the rows given to assemble_batteries with `message`; never returns.
using BatteryRowFailure = std::function<void(std::size_t index, const std::string& message)>;

// One battery per area-month of `rows`, areas in the order they first appear, months
// ascending. Every area-month has each hour 0..23 exactly once and one alpha; otherwise
// `fail` is called with the row at fault (a duplicate hour, an alpha that differs from the
// area-month's first, the first row of an area-month that lacks hours).
std::vector<AreaMonthBattery> assemble_batteries(const std::vector<BatteryRow>& rows,
                                                 const BatteryRowFailure& fail);

// Which of battery.csv's batteries to read: the SPEC's first-order one (u_up_mw, ...) or the
// refined one (u_up_refined_mw, ...; the same p_base_mw and alpha_per_h), docs/model.md §22.
enum class BatteryModel { spec, refined };

// The batteries of the run in `run_dir` (`model`'s limits): the folder must be a complete run (its
// manifest.json present and every listed file with its SHA-256, as the sweep's resume and the
// Python package check it) that lists battery.csv. Columns are found by name (later columns may be
// appended); values are checked (months 1..12, hours 0..23, limits and alpha finite and not
// negative). Throws InputError naming the folder or the file, line, column and value.
std::vector<AreaMonthBattery> read_run_batteries(const std::filesystem::path& run_dir,
                                                 BatteryModel model);

}  // namespace ewhflex
