#include "output_tables.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "activation_table.hpp"
#include "battery_tables.hpp"
#include "condition_kinds.hpp"
#include "dispatch_table.hpp"
#include "dispatch_tables.hpp"
#include "event_tables.hpp"
#include "flexibility_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "table_columns.hpp"

namespace ewhflex {
namespace {

std::uint64_t area_months(const Scenario& s) {
    return std::uint64_t(s.run().areas.size()) * s.run().months.size();
}

bool has_events(const Scenario& s) {
    return s.activation().present;
}

std::uint64_t events_per_area_month(const Scenario& s) {
    return s.activation().activation_directions.size() * s.activation().activation_starts().size() *
           s.activation().activation_windows_min.size();
}

bool has_dispatch(const Scenario& s) {
    return s.dispatch().present;
}

// Dispatches per area and month: the [dispatch] grid plus the products' (the products are
// not read here, so their starts are estimated from their count: one a quarter-hour at most).
std::uint64_t dispatches_per_area_month(const Scenario& s) {
    return s.dispatch().dispatch_directions.size() * s.dispatch().dispatch_starts().size() *
               s.dispatch().dispatch_windows_min.size() +
           s.dispatch().dispatch_products.size() * 2 * 96;
}

}  // namespace

const std::vector<OutputTable>& output_tables() {
    static const std::vector<OutputTable> tables{
        {"profiles.csv", profiles_column_infos(),
         "power of the three operating conditions per minute with standard errors (1440 rows "
         "per area × month)",
         true, [](const TableContext& c) { return profiles_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) { return area_months(s) * 1440; }, 90},
        {"flexibility.csv", flexibility_column_infos(),
         "ΔP± per window and start (`up`/`down`): `flex_mw` the paper's estimate, `raw_min_mw` "
         "the unclipped minimum, `flex_corrected_mw` the bias-corrected estimate and "
         "`flex_lo_mw` … `flex_hi_mw` its 95 % interval",
         true, [](const TableContext& c) { return flexibility_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) {
             return area_months(s) * DIRECTION_KINDS.size() * s.flexibility().windows_min.size() *
                    std::uint64_t(1440 / s.flexibility().start_step_min);
         },
         95},
        {"subaggregates.csv", subaggregates_column_infos(),
         "per sub-aggregate (zone × class) and month: nominal power, T_0^min, set-points, duty "
         "and cold-episode shares",
         true,
         [](const TableContext& c) { return subaggregates_rows(c.scenario, c.inputs, c.run); },
         [](const Scenario& s, const Inputs& in) {
             return area_months(s) * in.zones.size() * in.classes.size();
         },
         110},
        {"energy.csv", energy_column_infos(),
         "daily energy and cold-episode share per operating condition", true,
         [](const TableContext& c) { return energy_rows(c.scenario, c.inputs, c.run); },
         [](const Scenario& s, const Inputs&) { return area_months(s) * OPERATING_CONDITIONS; },
         45},
        {"run.json",
         {},
         "version, every resolved parameter, seed, heaters, replicas, threads, kernel, wall "
         "seconds, SHA-256 of every input file",
         false,
         [](const TableContext& c) { return run_json(c.scenario, c.inputs, c.run, c.info); },
         [](const Scenario&, const Inputs& in) { return 2500 + 200 * in.classes.size(); },
         1},
        {"battery.csv", battery_column_infos(),
         "the virtual battery per hour of the measured day (docs/model.md §22): base power, "
         "power limits (smallest over the hour), energy limits at the hour's start, leakage, "
         "each with its 95 % interval; then the refined battery's limits (the power held for "
         "an hour, the energy taken or given in four hours from the hour's start) and theirs",
         true, [](const TableContext& c) { return battery_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) { return area_months(s) * 24; }, 300},
        {"events.csv", events_column_infos(),
         "per activation event (with `[activation]`): delivered power (`delivered_mw`; "
         "`delivered_corrected_mw` bias-corrected, with its 95 % interval `delivered_lo_mw` … "
         "`delivered_hi_mw`) beside the potential ΔP±, window, rebound and net energies, "
         "recovery, cold shares",
         true, [](const TableContext& c) { return events_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) { return area_months(s) * events_per_area_month(s); },
         160, has_events},
        {"activation.csv", activation_column_infos(),
         "per event and minute since τ (with `[activation]`): base and event power, their "
         "difference and its standard error",
         true, [](const TableContext& c) { return activation_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) {
             std::uint64_t minutes = 0;
             for (int w : s.activation().activation_windows_min)
                 minutes += std::uint64_t(w + s.activation().activation_horizon_min);
             return area_months(s) * s.activation().activation_directions.size() *
                    s.activation().activation_starts().size() * minutes;
         },
         70, has_events},
        {"dispatch.csv", dispatch_column_infos(),
         "per dispatch (with `[dispatch]`): the firm MW the priority controller holds and its "
         "95 % interval, beside the open-loop step and the potential ΔP±; rebound, recovery, "
         "net and stored energy, cold shares (empty `rebound_cap`: free release); `battery_mw` the "
         "virtual battery's flat bid for the same start and window, `battery_refined_mw` the "
         "refined battery's",
         true, [](const TableContext& c) { return dispatch_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) {
             return area_months(s) * dispatches_per_area_month(s);
         },
         190, has_dispatch},
        {"dispatch_minutes.csv", dispatch_minutes_column_infos(),
         "per dispatch and minute since τ (with `[dispatch]`): base and dispatched power at the "
         "firm bid, their difference and its standard error",
         true, [](const TableContext& c) { return dispatch_minute_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) {
             std::uint64_t minutes = 0;
             for (int w : s.dispatch().dispatch_windows_min)
                 minutes += std::uint64_t(w + s.dispatch().dispatch_horizon_min);
             return area_months(s) * (s.dispatch().dispatch_directions.size() *
                                          s.dispatch().dispatch_starts().size() * minutes +
                                      s.dispatch().dispatch_products.size() * 2 * 96 * 1440);
         },
         75, has_dispatch},
        {"battery_check.csv", battery_check_column_infos(),
         "per area, month, direction and window (with `[dispatch]`): the battery's flat bid over "
         "the simulated firm MW, mean, smallest and largest (`max_ratio` the worst "
         "over-promise) over the dispatches whose firm MW is above 0 (`ratios` of them), and "
         "the share of dispatches where the battery promises more than the firm MW's lower "
         "bound; then the same four for the refined battery",
         true, [](const TableContext& c) { return battery_check_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) { return area_months(s) * 2 * 8; }, 110,
         has_dispatch},
        {"products.csv", products_column_infos(),
         "per product of `dispatch.products` and fleet direction: the MW the fleet qualifies "
         "for (the smallest firm lower bound over the product's starts, if at least its "
         "minimum), the binding start and criterion",
         true, [](const TableContext& c) { return product_rows(c.scenario, c.inputs, c.run); },
         [](const Scenario& s, const Inputs&) {
             return area_months(s) * s.dispatch().dispatch_products.size() * 2;
         },
         80, has_dispatch},
    };
    return tables;
}

const OutputTable& output_table(std::string_view name) {
    for (const OutputTable& t : output_tables())
        if (t.name == name) return t;
    throw std::out_of_range("no output table " + std::string(name));
}

std::vector<const OutputTable*> output_tables_for(const Scenario& s) {
    std::vector<const OutputTable*> tables;
    for (const OutputTable& t : output_tables())
        if (!t.written_for || t.written_for(s)) tables.push_back(&t);
    return tables;
}

std::string table_header(const OutputTable& table) {
    return header_names(table.columns);
}

std::string table_text(const OutputTable& table, const TableContext& context) {
    if (table.columns.empty()) return table.write(context);
    return table_header(table) + "\n" + table.write(context);
}

std::uint64_t estimated_output_bytes(const Scenario& s, const Inputs& in) {
    std::uint64_t bytes = 0;
    for (const OutputTable* t : output_tables_for(s))
        bytes += t->estimated_rows(s, in) * t->bytes_per_row;
    return bytes;
}

std::string output_tables_markdown() {
    std::string out = "| file | columns | what |\n|---|---|---|\n";
    for (const OutputTable& t : output_tables())
        out += fmt::format("| `{}` | {} | {} |\n", t.name,
                           t.columns.empty() ? "-" : fmt::format("`{}`", table_header(t)),
                           t.description);
    return out;
}

std::string output_tables_help() {
    std::string out =
        "Outputs (in --out; a sweep writes the CSVs as long tables with a 'case' "
        "column):\n";
    for (const OutputTable& t : output_tables())
        out += fmt::format("  {:<18} {}\n", t.name, t.description);
    return out;
}

}  // namespace ewhflex
