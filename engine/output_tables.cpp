#include "output_tables.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ewhflex {
namespace {

std::uint64_t area_months(const Scenario& s) {
    return std::uint64_t(s.areas.size()) * s.months.size();
}

}  // namespace

const std::vector<OutputTable>& output_tables() {
    static const std::vector<OutputTable> tables{
        {"profiles.csv", "area,month,minute,base_mw,max_mw,min_mw,base_se_mw,max_se_mw,min_se_mw",
         "power of the three operating conditions per minute with standard errors (1440 rows "
         "per area × month)",
         true, [](const TableContext& c) { return profiles_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) { return area_months(s) * 1440; }, 90},
        {"flexibility.csv",
         "area,month,direction,window_min,start_min,flex_mw,raw_min_mw,flex_lo_mw,flex_hi_mw,"
         "energy_mwh",
         "ΔP± per window and start (`up`/`down`) with its 95 % interval; `raw_min_mw` is the "
         "unclipped minimum",
         true, [](const TableContext& c) { return flexibility_rows(c.scenario, c.run); },
         [](const Scenario& s, const Inputs&) {
             return area_months(s) * 2 * s.windows_min.size() *
                    std::uint64_t(1440 / s.start_step_min);
         },
         85},
        {"subaggregates.csv",
         "area,zone,class,month,nominal_mw,t0min_c,tsp_min_unclamped_c,tsp_min_c,duty_base,"
         "duty_max,duty_min,cold_share_base,cold_share_max,cold_share_min",
         "per sub-aggregate (zone × class) and month: nominal power, T_0^min, set-points, duty "
         "and cold-episode shares",
         true,
         [](const TableContext& c) { return subaggregates_rows(c.scenario, c.inputs, c.run); },
         [](const Scenario& s, const Inputs& in) {
             return area_months(s) * in.zones.size() * in.classes.size();
         },
         110},
        {"energy.csv", "area,month,operating_condition,daily_energy_mwh,cold_episode_share",
         "daily energy and cold-episode share per operating condition", true,
         [](const TableContext& c) { return energy_rows(c.scenario, c.inputs, c.run); },
         [](const Scenario& s, const Inputs&) { return area_months(s) * 3; }, 45},
        {"run.json", "",
         "version, every resolved parameter, seed, heaters, replicas, threads, kernel, wall "
         "seconds, SHA-256 of every input file",
         false, [](const TableContext& c) { return run_json(c.scenario, c.inputs, c.run, c.info); },
         [](const Scenario&, const Inputs& in) { return 2500 + 200 * in.classes.size(); }, 1},
    };
    return tables;
}

const OutputTable& output_table(std::string_view name) {
    for (const OutputTable& t : output_tables())
        if (t.name == name) return t;
    throw std::out_of_range("no output table " + std::string(name));
}

std::string table_text(const OutputTable& table, const TableContext& context) {
    if (table.columns.empty()) return table.write(context);
    return std::string(table.columns) + "\n" + table.write(context);
}

std::uint64_t estimated_output_bytes(const Scenario& s, const Inputs& in) {
    std::uint64_t bytes = 0;
    for (const OutputTable& t : output_tables()) bytes += t.estimated_rows(s, in) * t.bytes_per_row;
    return bytes;
}

std::string output_tables_markdown() {
    std::string out = "| file | columns | what |\n|---|---|---|\n";
    for (const OutputTable& t : output_tables())
        out += fmt::format("| `{}` | {} | {} |\n", t.name,
                           t.columns.empty() ? "-" : fmt::format("`{}`", t.columns), t.description);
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
