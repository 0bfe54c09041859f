// The output tables' column declarations (engine/output/table_columns.hpp): a row written with a
// distinct value in every field reads back, cell by cell and by column name, as the field of
// that name, so that two columns swapped in a declaration (or a value under the wrong name)
// fail here; a column's name means one thing in every table; units agree with the names.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <variant>

#include "model_run.hpp"
#include "output_tables.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "table_columns.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

// What a cell must read back as: a name, or a number (exact: every value below is a short
// binary fraction that the table's decimals hold exactly).
using Want = std::variant<std::string, double>;
using Wanted = std::map<std::string, Want>;

// The cells of data row `row` (from 0) of a CSV table without quoted cells, by column name.
std::map<std::string, std::string> row_cells(const std::string& text, std::size_t row) {
    std::istringstream lines(text);
    std::string header, line;
    std::getline(lines, header);
    for (std::size_t i = 0; i <= row; ++i)
        if (!std::getline(lines, line)) ADD_FAILURE() << "no data row " << row << " in\n" << text;
    std::map<std::string, std::string> cells;
    std::istringstream names(header), values(line);
    for (std::string name, value; std::getline(names, name, ',');) {
        std::getline(values, value, ',');
        cells[name] = value;
    }
    return cells;
}

// Every column of `table` is in `wanted` (so a new column must say here which field it holds)
// and its cell in data row `row` of the table's text is the wanted value.
void expect_row(const std::string& table, const TableContext& context, std::size_t row,
                const Wanted& wanted) {
    SCOPED_TRACE(table);
    const OutputTable& t = output_table(table);
    std::set<std::string> declared, listed;
    for (const ColumnInfo& c : t.columns) declared.emplace(c.name);
    for (const auto& [name, want] : wanted) listed.insert(name);
    EXPECT_EQ(declared, listed) << "the test must list every column of " << table;
    const auto cells = row_cells(table_text(t, context), row);
    for (const auto& [name, want] : wanted) {
        const auto cell = cells.find(name);
        ASSERT_NE(cell, cells.end()) << "column " << name;
        if (const auto* text = std::get_if<std::string>(&want))
            EXPECT_EQ(cell->second, *text) << "column " << name;
        else
            EXPECT_EQ(test::csv_number(cell->second), std::get<double>(want)) << "column " << name;
    }
}

// A value per call, each one different: 1.5, 2.5, ...
struct Distinct {
    double next = 0.5;
    double operator()() { return next += 1.0; }
};

struct Synthetic {
    Scenario s;
    Inputs in;
    ModelRun r;
    TableContext context() const { return {s, in, r, {1, 1, "reference", 0.0}}; }
};

Synthetic synthetic() {
    Synthetic x;
    x.s.run().areas = {"Sicily", "Sardinia"};  // rows of the second, so that an index is no name
    Product p;
    p.name = "block";
    x.in.products = {Product{}, p};
    return x;
}

TEST(TableColumns, ProfilesAndFlexibilityReadBackByName) {
    Synthetic x = synthetic();
    Distinct v;
    AreaMonth am{1, 7, {}, {}, {}};
    for (int k = 0; k < OPERATING_CONDITIONS; ++k) {
        am.profile_mw[k].assign(kernels::MINUTES_PER_DAY, 0.0);
        am.profile_se_mw[k].assign(kernels::MINUTES_PER_DAY, 0.0);
    }
    const int minute = 17;
    Wanted profile{{"area", "Sardinia"}, {"month", 7.0}, {"minute", double(minute)}};
    for (const auto& [name, series] : {std::pair{"base_mw", &am.profile_mw[BASE]},
                                       {"max_mw", &am.profile_mw[MAX]},
                                       {"min_mw", &am.profile_mw[MIN]},
                                       {"base_se_mw", &am.profile_se_mw[BASE]},
                                       {"max_se_mw", &am.profile_se_mw[MAX]},
                                       {"min_se_mw", &am.profile_se_mw[MIN]}})
        profile[name] = (*series)[minute] = v();
    FlexPoint f{30, 600, v(), v(), v()};  // window, start, flex_mw, energy_mwh, raw_min_mw
    f.raw_corrected_mw = v();
    f.raw_lo_mw = v();
    f.raw_hi_mw = v();
    am.flex[std::size_t(Direction::Down)] = {f};
    x.r.area_months = {am};
    expect_row("profiles.csv", x.context(), minute, profile);
    // Up has no points: the one row is the downward one.
    expect_row("flexibility.csv", x.context(), 0,
               {{"area", "Sardinia"},
                {"month", 7.0},
                {"direction", "down"},
                {"window_min", 30.0},
                {"start_min", 600.0},
                {"flex_mw", f.flex_mw},
                {"energy_mwh", f.energy_mwh},
                {"raw_min_mw", f.raw_min_mw},
                {"flex_corrected_mw", f.raw_corrected_mw},
                {"flex_lo_mw", f.raw_lo_mw},
                {"flex_hi_mw", f.raw_hi_mw}});
}

TEST(TableColumns, EventTablesReadBackByName) {
    Synthetic x = synthetic();
    Distinct v;
    EventResult e;
    e.area = 1;
    e.month = 7;
    e.spec = {Direction::Down, 600, 30, 45};
    e.potential_mw = v();
    e.delivered_mw = v();
    e.delivered_corrected_mw = v();
    e.delivered_lo_mw = v();
    e.delivered_hi_mw = v();
    e.delivered_mean_mw = v();
    e.window_energy_mwh = v();
    e.rebound_peak_mw = v();
    e.rebound_energy_mwh = v();
    e.recovery_min = 41;
    e.net_energy_mwh = v();
    e.cold_share_base = v();
    e.cold_share_event = v();
    e.base_mw = {v(), v(), v()};
    e.event_mw = {v(), v(), v()};
    e.delta_se_mw = {v(), v(), v()};
    x.r.events = {e};
    const Wanted key{{"area", "Sardinia"},
                     {"month", 7.0},
                     {"direction", "down"},
                     {"start_min", 600.0},
                     {"window_min", 30.0}};
    Wanted event = key;
    event.insert({{"potential_mw", e.potential_mw},
                  {"delivered_mw", e.delivered_mw},
                  {"delivered_corrected_mw", e.delivered_corrected_mw},
                  {"delivered_lo_mw", e.delivered_lo_mw},
                  {"delivered_hi_mw", e.delivered_hi_mw},
                  {"delivered_mean_mw", e.delivered_mean_mw},
                  {"window_energy_mwh", e.window_energy_mwh},
                  {"rebound_peak_mw", e.rebound_peak_mw},
                  {"rebound_energy_mwh", e.rebound_energy_mwh},
                  {"recovery_min", 41.0},
                  {"net_energy_mwh", e.net_energy_mwh},
                  {"cold_share_base", e.cold_share_base},
                  {"cold_share_event", e.cold_share_event}});
    expect_row("events.csv", x.context(), 0, event);
    Wanted minute = key;
    minute.insert({{"minute", 2.0},
                   {"base_mw", e.base_mw[2]},
                   {"event_mw", e.event_mw[2]},
                   {"delta_mw", e.event_mw[2] - e.base_mw[2]},
                   {"delta_se_mw", e.delta_se_mw[2]}});
    expect_row("activation.csv", x.context(), 2, minute);
}

TEST(TableColumns, DispatchTablesReadBackByName) {
    Synthetic x = synthetic();
    Distinct v;
    DispatchResult d;
    d.area = 1;
    d.month = 7;
    d.spec = {Direction::Up, 1080, 60, 120, 0.5};
    d.measured_day = 3;
    d.firm_mw = v();
    d.firm_lo_mw = v();
    d.firm_hi_mw = v();
    d.replica_mean_mw = v();
    d.open_loop_mw = v();
    d.potential_mw = v();
    d.battery_mw = v();
    d.battery_refined_mw = v();
    d.rebound_peak_mw = v();
    d.rebound_energy_mwh = v();
    d.recovery_min = 77;
    d.net_energy_mwh = v();
    d.stored_mwh_at_horizon = v();
    d.cold_share_base = v();
    d.cold_share_dispatch = v();
    d.candidate_passes = 19;
    d.base_mw = {v(), v()};
    d.dispatched_mw = {v(), v()};
    d.delta_se_mw = {v(), v()};
    x.r.dispatches = {d};
    const Wanted key{{"area", "Sardinia"},  {"month", 7.0},       {"direction", "up"},
                     {"start_min", 1080.0}, {"window_min", 60.0}, {"rebound_cap", 0.5}};
    Wanted dispatch = key;
    dispatch.insert({{"firm_mw", d.firm_mw},
                     {"firm_lo_mw", d.firm_lo_mw},
                     {"firm_hi_mw", d.firm_hi_mw},
                     {"open_loop_mw", d.open_loop_mw},
                     {"potential_mw", d.potential_mw},
                     {"rebound_peak_mw", d.rebound_peak_mw},
                     {"rebound_energy_mwh", d.rebound_energy_mwh},
                     {"recovery_min", 77.0},
                     {"net_energy_mwh", d.net_energy_mwh},
                     {"stored_mwh_at_horizon", d.stored_mwh_at_horizon},
                     {"cold_share_base", d.cold_share_base},
                     {"cold_share_dispatch", d.cold_share_dispatch},
                     {"horizon_min", 120.0},
                     {"firm_replica_mean_mw", d.replica_mean_mw},
                     {"measured_day", 3.0},
                     {"candidate_passes", 19.0},
                     {"battery_mw", d.battery_mw},
                     {"battery_refined_mw", d.battery_refined_mw}});
    expect_row("dispatch.csv", x.context(), 0, dispatch);
    Wanted minute = key;
    minute.insert({{"minute", 1.0},
                   {"base_mw", d.base_mw[1]},
                   {"dispatched_mw", d.dispatched_mw[1]},
                   {"delta_mw", d.dispatched_mw[1] - d.base_mw[1]},
                   {"delta_se_mw", d.delta_se_mw[1]}});
    expect_row("dispatch_minutes.csv", x.context(), 1, minute);
    // Free release is an empty rebound_cap.
    x.r.dispatches[0].spec.rebound_cap = -1.0;
    EXPECT_EQ(row_cells(table_text(output_table("dispatch.csv"), x.context()), 0)["rebound_cap"],
              "");

    ProductResult p{1, 7, 1, Direction::Down, v(), v(), 1095, "firm_lower_bound", v()};
    x.r.products = {p};
    expect_row("products.csv", x.context(), 0,
               {{"area", "Sardinia"},
                {"month", 7.0},
                {"product", "block"},
                {"direction", "down"},
                {"qualified_mw", p.qualified_mw},
                {"firm_lo_mw", p.firm_lo_mw},
                {"binding_start_min", 1095.0},
                {"criterion", "firm_lower_bound"},
                {"rebound_peak_mw", p.rebound_peak_mw}});
}

TEST(TableColumns, BatteryTableReadsBackByName) {
    Synthetic x = synthetic();
    Distinct v;
    AreaBattery b{1, 7, {}, {}, {}, {}, {}, {}};
    const int hour = 5;
    for (Battery* battery : {&b.value, &b.lo, &b.hi, &b.refined, &b.refined_lo, &b.refined_hi}) {
        BatteryHour& h = battery->hours[hour];
        h = {v(), v(), v(), v(), v()};
    }
    b.value.alpha_per_h = 0.0078125;  // 2^-7: exact in the column's 8 decimals
    x.r.batteries = {b};
    Wanted wanted{
        {"area", "Sardinia"}, {"month", 7.0}, {"hour", double(hour)}, {"alpha_per_h", 0.0078125}};
    for (const auto& [suffix, battery] :
         {std::pair{"", &b.value}, {"_lo", &b.lo}, {"_hi", &b.hi}}) {
        const BatteryHour& h = battery->hours[hour];
        wanted[std::string("p_base") + suffix + "_mw"] = h.p_base_mw;
        wanted[std::string("u_up") + suffix + "_mw"] = h.u_up_mw;
        wanted[std::string("u_down") + suffix + "_mw"] = h.u_down_mw;
        wanted[std::string("e_up") + suffix + "_mwh"] = h.e_up_mwh;
        wanted[std::string("e_down") + suffix + "_mwh"] = h.e_down_mwh;
    }
    // The refined battery has no base power of its own (docs/model.md §22).
    for (const auto& [suffix, battery] :
         {std::pair{"", &b.refined}, {"_lo", &b.refined_lo}, {"_hi", &b.refined_hi}}) {
        const BatteryHour& h = battery->hours[hour];
        wanted[std::string("u_up_refined") + suffix + "_mw"] = h.u_up_mw;
        wanted[std::string("u_down_refined") + suffix + "_mw"] = h.u_down_mw;
        wanted[std::string("e_up_refined") + suffix + "_mwh"] = h.e_up_mwh;
        wanted[std::string("e_down_refined") + suffix + "_mwh"] = h.e_down_mwh;
    }
    expect_row("battery.csv", x.context(), hour, wanted);
}

// battery_check.csv: two dispatches of one group whose SPEC and refined bids give different
// ratios, extremes and over-promise shares (all exact in six decimals), so that a column taken
// from the other battery or the other statistic fails.
TEST(TableColumns, BatteryCheckReadsBackByName) {
    Synthetic x = synthetic();
    const auto dispatch = [](double firm, double lo, double spec, double refined) {
        DispatchResult d;
        d.area = 1;
        d.month = 7;
        d.spec = {Direction::Down, 1080, 240, 120, -1.0};
        d.firm_mw = firm;
        d.firm_lo_mw = lo;
        d.battery_mw = spec;
        d.battery_refined_mw = refined;
        return d;
    };
    // SPEC ratios 1.5 and 0.5, over the lower bound once; refined 0.75 and 1.75, twice.
    x.r.dispatches = {dispatch(8, 4, 12, 6), dispatch(16, 12, 8, 28)};
    expect_row("battery_check.csv", x.context(), 0,
               {{"area", "Sardinia"},
                {"month", 7.0},
                {"direction", "down"},
                {"window_min", 240.0},
                {"dispatches", 2.0},
                {"ratios", 2.0},
                {"mean_ratio", 1.0},
                {"min_ratio", 0.5},
                {"max_ratio", 1.5},
                {"over_promise_share", 0.5},
                {"refined_mean_ratio", 1.25},
                {"refined_min_ratio", 0.75},
                {"refined_max_ratio", 1.75},
                {"refined_over_promise_share", 1.0}});
}

// subaggregates.csv and energy.csv come from a run's tallies and set-points: a small run's,
// its tallies replaced by ones whose duty and cold share differ by condition.
TEST(TableColumns, SubaggregatesAndEnergyReadBackByName) {
    const Scenario s = test::small_paper_scenario(128, 200, {2});
    const Inputs& in = test::paper_inputs();
    ModelRun r = run_model(s, in, kernels::select_kernel(""));
    for (std::size_t t = 0; t < r.types.size(); ++t)
        for (std::size_t mi = 0; mi < s.run().months.size(); ++mi)
            for (int k = 0; k < OPERATING_CONDITIONS; ++k) {
                ConditionTally& tally = r.tallies(t, mi, k);
                tally.on.fill(10 * (k + 1));
                tally.episodes = 64;
                tally.cold_episodes = 8 * (k + 1);  // shares 1/8, 2/8, 3/8
            }
    const TableContext context{s, in, r, {1, 1, "reference", 0.0}};
    std::size_t row = 0;
    for (std::size_t a = 0; a < s.run().areas.size(); ++a)
        for (std::size_t t = 0; t < r.types.size(); ++t) {
            const double nominal = r.nominal_mw(Eigen::Index(a), Eigen::Index(t));
            if (nominal <= 0.0) continue;
            const SubaggregateType& type = r.types[t];
            const SetPoints& sp = r.set_points.at(type.ewh_class, 0);
            const auto duty = [&](int k) { return mean_duty(r.tallies(t, 0, k), s.run()); };
            const auto share = [&](int k) { return cold_share(r.tallies(t, 0, k)); };
            SCOPED_TRACE("row " + std::to_string(row));
            const auto cells =
                row_cells(table_text(output_table("subaggregates.csv"), context), row++);
            EXPECT_EQ(cells.size(), output_table("subaggregates.csv").columns.size());
            EXPECT_EQ(cells.at("area"), s.run().areas[a]);
            EXPECT_EQ(cells.at("zone"), in.zones[type.zone]);
            EXPECT_EQ(cells.at("class"), in.classes[type.ewh_class].name);
            EXPECT_EQ(cells.at("month"), std::to_string(s.run().months[0]));
            const std::vector<std::pair<std::string, double>> numbers{
                {"nominal_mw", nominal},
                {"t0min_c", sp.t0min_c},
                {"tsp_min_unclamped_c", sp.min_unclamped_c},
                {"tsp_min_c", sp.min_c},
                {"duty_base", duty(BASE)},
                {"duty_max", duty(MAX)},
                {"duty_min", duty(MIN)},
                {"cold_share_base", share(BASE)},
                {"cold_share_max", share(MAX)},
                {"cold_share_min", share(MIN)}};
            for (const auto& [name, value] : numbers)
                EXPECT_NEAR(test::csv_number(cells.at(name)), value, 5e-5 * (1 + 1e-9)) << name;
        }
    EXPECT_GT(row, 1u);
    const std::string energy = table_text(output_table("energy.csv"), context);
    for (int k = 0; k < OPERATING_CONDITIONS; ++k) {
        const auto cells = row_cells(energy, std::size_t(k));
        EXPECT_EQ(cells.size(), output_table("energy.csv").columns.size());
        EXPECT_EQ(cells.at("area"), s.run().areas[0]);
        EXPECT_EQ(cells.at("month"), std::to_string(s.run().months[0]));
        EXPECT_EQ(cells.at("operating_condition"), CONDITION_KINDS[std::size_t(k)].name);
        double mwh = 0.0;
        for (double p : r.area_months[0].profile_mw[k]) mwh += p / 60.0;
        EXPECT_NEAR(test::csv_number(cells.at("daily_energy_mwh")), mwh, 5e-7 * (1 + 1e-9));
        EXPECT_EQ(test::csv_number(cells.at("cold_episode_share")), (k + 1) / 8.0);
    }
}

// Python reads the tables by column name (units, dimensions, labels, empty-is-missing), and
// xarray merges a group's tables on their shared names: a name must mean one thing.
TEST(TableColumns, ANameMeansOneThingInEveryTable) {
    std::map<std::string_view, std::pair<const OutputTable*, ColumnInfo>> first;
    for (const OutputTable& t : output_tables())
        for (const ColumnInfo& c : t.columns) {
            const auto [it, inserted] = first.try_emplace(c.name, &t, c);
            if (inserted) continue;
            const ColumnInfo& was = it->second.second;
            SCOPED_TRACE(std::string(c.name) + " in " + std::string(t.name) + " and " +
                         std::string(it->second.first->name));
            EXPECT_EQ(c.unit, was.unit);
            EXPECT_EQ(c.key, was.key);
            EXPECT_EQ(c.format == CellFormat::label, was.format == CellFormat::label);
            EXPECT_EQ(c.format == CellFormat::optional, was.format == CellFormat::optional);
        }
}

// The tables' naming convention: a name ending in a unit's suffix has that unit, duties and
// shares are fractions, and a name or a key without a unit (area, month) declares none.
TEST(TableColumns, UnitsAgreeWithTheirNames) {
    const std::vector<std::pair<std::string_view, std::string_view>> suffixes{
        {"_mwh", "MWh"}, {"_mw", "MW"}, {"_c", "degC"}, {"_min", "min"}};
    for (const OutputTable& t : output_tables())
        for (const ColumnInfo& c : t.columns) {
            SCOPED_TRACE(std::string(t.name) + " column " + std::string(c.name));
            if (c.format == CellFormat::label) {
                EXPECT_EQ(c.unit, "");
            }
            if (c.name.starts_with("duty_") || c.name.find("share") != std::string_view::npos) {
                EXPECT_EQ(c.unit, "1");
                continue;
            }
            for (const auto& [suffix, unit] : suffixes)
                if (c.name.ends_with(suffix)) {
                    EXPECT_EQ(c.unit, unit);
                    break;
                }
        }
}

// A table's key columns are its dimensions (Python's Dataset dimensions, docs/model.md §9-§22):
// each table's, by name, in front of its values; a value column flagged as a key (or a key as
// a value) moves a dimension in every reader of the tables.
TEST(TableColumns, EachTableHasItsKeysInFront) {
    const std::vector<std::string_view> event{"area", "month", "direction", "start_min",
                                              "window_min"};
    const auto with = [](std::vector<std::string_view> keys, std::string_view more) {
        keys.push_back(more);
        return keys;
    };
    const std::vector<std::string_view> dispatch = with(event, "rebound_cap");
    const std::map<std::string_view, std::vector<std::string_view>> keys{
        {"profiles.csv", {"area", "month", "minute"}},
        {"flexibility.csv", {"area", "month", "direction", "window_min", "start_min"}},
        {"subaggregates.csv", {"area", "zone", "class", "month"}},
        {"energy.csv", {"area", "month", "operating_condition"}},
        {"battery.csv", {"area", "month", "hour"}},
        {"events.csv", event},
        {"activation.csv", with(event, "minute")},
        {"dispatch.csv", dispatch},
        {"dispatch_minutes.csv", with(dispatch, "minute")},
        {"battery_check.csv", {"area", "month", "direction", "window_min"}},
        {"products.csv", {"area", "month", "product", "direction"}},
    };
    std::size_t checked = 0;
    for (const OutputTable& t : output_tables()) {
        if (t.columns.empty()) continue;
        SCOPED_TRACE(std::string(t.name));
        const auto it = keys.find(t.name);
        ASSERT_NE(it, keys.end()) << "a table with columns but no expected keys here";
        std::vector<std::string_view> front;
        for (const ColumnInfo& c : t.columns)
            if (c.key) front.push_back(c.name);
        EXPECT_EQ(front, it->second);
        for (std::size_t i = 0; i < t.columns.size(); ++i)
            EXPECT_EQ(t.columns[i].key, i < front.size()) << t.columns[i].name;
        ++checked;
    }
    EXPECT_EQ(checked, keys.size());
}

TEST(TableColumns, AnAccessorOfAnotherKindThanItsFormatThrows) {
    std::string out;
    EXPECT_THROW(append_cell(out, {"x", "MW", CellFormat::fixed, 6}, CellValue{std::int64_t(1)}),
                 std::bad_variant_access);
    append_cell(out, {"x", "MW", CellFormat::fixed, 3}, CellValue{0.25});
    append_cell(out, {"c", "1", CellFormat::optional}, CellValue{double(NAN)});
    append_cell(out, {"c", "1", CellFormat::optional}, CellValue{0.5});
    append_cell(out, {"n", "", CellFormat::label}, CellValue{std::string("a,b")});
    EXPECT_EQ(out, "0.2500.5\"a,b\"");
}

}  // namespace
}  // namespace ewhflex
