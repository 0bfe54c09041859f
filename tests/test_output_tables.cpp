// The registry of output files (engine/output/output_tables.hpp): the README's output table is the
// registry's, every writer writes rows with as many cells as its columns and at most as many rows
// as its estimate, the event tables hold each result under its column's name, and labels and
// names are written as RFC 4180 CSV.
#include <gtest/gtest.h>

#include <charconv>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "activation_table.hpp"
#include "csv_write.hpp"
#include "dispatch_table.hpp"
#include "file_access.hpp"
#include "model_run.hpp"
#include "output_tables.hpp"
#include "run_files.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

TEST(OutputTables, TheReadmeTableIsTheRegistrys) {
    const std::string readme = read_file(std::string(EWHFLEX_SOURCE_DIR) + "/README.md");
    EXPECT_NE(readme.find(output_tables_markdown()), std::string::npos)
        << "README.md must hold this table (generated from engine/output/output_tables.cpp):\n"
        << output_tables_markdown();
}

// The paper's case, small, with [activation] (two windows, a short horizon): a run of it
// writes every table of the registry.
Scenario with_events() {
    Scenario s = test::small_paper_scenario(128, 200, {8});
    s.activation().present = true;
    s.activation().activation_windows_min = {30, 60};
    s.activation().activation_horizon_min = 45;
    return s;
}

// The paper's case, small, with [dispatch] (Sicily, two windows, a product).
Scenario with_dispatch() {
    Scenario s = test::small_paper_scenario(128, 200, {8});
    s.run().areas = {"Sicily"};
    s.run().replicas = 3;
    s.dispatch().present = true;
    s.dispatch().dispatch_start_min = {1080};
    s.dispatch().dispatch_windows_min = {30, 60};
    s.dispatch().dispatch_horizon_min = 45;
    s.dispatch().dispatch_products = {"fcr"};
    return s;
}

// The cells of a CSV table (no quoted cells) by column name.
std::map<std::string, std::vector<std::string>> cells_by_column(const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    std::vector<std::string> names;
    std::getline(lines, line);
    for (std::istringstream cells(line); std::getline(cells, names.emplace_back(), ',');) {
    }
    names.pop_back();
    std::map<std::string, std::vector<std::string>> columns;
    while (std::getline(lines, line)) {
        std::istringstream cells(line);
        for (const std::string& name : names)
            std::getline(cells, columns[name].emplace_back(), ',');
    }
    return columns;
}

// A cell written with 6 decimals holds `value` to half a unit of the sixth (plus the
// double's own rounding at the value's scale).
void expect_written(const std::string& cell, double value, const std::string& what) {
    EXPECT_NEAR(test::csv_number(cell), value, 5e-7 * (1.0 + 1e-9) + 1e-15 * std::abs(value))
        << what << ": " << cell;
}

TEST(OutputTables, RowsHaveTheRegistrysColumnsAndEstimates) {
    // A plain run writes the tables without written_for; [activation] adds the events',
    // [dispatch] the dispatches' and products'.
    for (const Scenario& s :
         {test::small_paper_scenario(128, 200, {2}), with_events(), with_dispatch()}) {
        const Inputs in = load_inputs(s);
        const ModelRun r = run_model(s, in, kernels::select_kernel(""));
        EXPECT_EQ(output_tables_for(s).size(), output_tables().size() -
                                                   (s.activation().present ? 0 : 2) -
                                                   (s.dispatch().present ? 0 : 4));
        for (const OutputTable* table : output_tables_for(s)) {
            const OutputTable& t = *table;
            if (t.columns.empty()) continue;
            const std::string text = table_text(t, {s, in, r, {1, 1, "reference", 0.0}});
            std::istringstream lines(text);
            std::string line;
            std::getline(lines, line);
            EXPECT_EQ(line, table_header(t));
            const auto cells = std::ptrdiff_t(t.columns.size());
            std::uint64_t rows = 0;
            while (std::getline(lines, line)) {
                ++rows;
                ASSERT_EQ(std::count(line.begin(), line.end(), ',') + 1, cells)
                    << t.name << ": " << line;
            }
            EXPECT_GT(rows, 0u) << t.name;
            // The size printed before a run and the memory check rest on these counts: exact,
            // or above where an area has no heaters of some zone (subaggregates.csv).
            EXPECT_LE(rows, t.estimated_rows(s, in))
                << t.name << ", activation " << s.activation().present;
        }
    }
}

// dispatch.csv, dispatch_minutes.csv and products.csv hold each field of the results under
// the column of its name.
TEST(OutputTables, DispatchTablesHoldEachResultUnderItsColumn) {
    const Scenario s = with_dispatch();
    const Inputs in = load_inputs(s);
    const ModelRun r = run_model(s, in, kernels::select_kernel(""));
    const TableContext context{s, in, r, {1, 1, "reference", 0.0}};
    auto rows = cells_by_column(table_text(output_table("dispatch.csv"), context));
    ASSERT_EQ(rows["area"].size(), r.dispatches.size());
    using D = DispatchResult;
    const std::vector<std::pair<std::string, std::function<double(const D&)>>> fields{
        {"month", [](const D& d) { return double(d.month); }},
        {"start_min", [](const D& d) { return double(d.spec.start_min); }},
        {"window_min", [](const D& d) { return double(d.spec.window_min); }},
        {"firm_mw", [](const D& d) { return d.firm_mw; }},
        {"firm_lo_mw", [](const D& d) { return d.firm_lo_mw; }},
        {"firm_hi_mw", [](const D& d) { return d.firm_hi_mw; }},
        {"open_loop_mw", [](const D& d) { return d.open_loop_mw; }},
        {"potential_mw", [](const D& d) { return d.potential_mw; }},
        {"rebound_peak_mw", [](const D& d) { return d.rebound_peak_mw; }},
        {"rebound_energy_mwh", [](const D& d) { return d.rebound_energy_mwh; }},
        {"recovery_min", [](const D& d) { return double(d.recovery_min); }},
        {"net_energy_mwh", [](const D& d) { return d.net_energy_mwh; }},
        {"stored_mwh_at_horizon", [](const D& d) { return d.stored_mwh_at_horizon; }},
        {"cold_share_base", [](const D& d) { return d.cold_share_base; }},
        {"cold_share_dispatch", [](const D& d) { return d.cold_share_dispatch; }},
        {"horizon_min", [](const D& d) { return double(d.spec.horizon_min); }},
        {"firm_replica_mean_mw", [](const D& d) { return d.replica_mean_mw; }},
        {"measured_day", [](const D& d) { return double(d.measured_day); }},
        {"candidate_passes", [](const D& d) { return double(d.candidate_passes); }},
        {"battery_mw", [](const D& d) { return d.battery_mw; }},
        {"battery_refined_mw", [](const D& d) { return d.battery_refined_mw; }},
    };
    for (std::size_t i = 0; i < r.dispatches.size(); ++i) {
        const D& d = r.dispatches[i];
        EXPECT_EQ(rows["area"][i], s.run().areas[d.area]);
        EXPECT_EQ(rows["direction"][i], direction_kind(d.spec.direction).name);
        EXPECT_EQ(rows["rebound_cap"][i], "");
        for (const auto& [name, field] : fields)
            expect_written(rows[name][i], field(d), name + ", dispatch " + std::to_string(i));
    }
    auto minutes = cells_by_column(table_text(output_table("dispatch_minutes.csv"), context));
    std::size_t row = 0;
    for (const D& d : r.dispatches)
        for (std::size_t m = 0; m < d.base_mw.size(); ++m, ++row) {
            ASSERT_LT(row, minutes["minute"].size());
            EXPECT_EQ(minutes["start_min"][row], std::to_string(d.spec.start_min));
            EXPECT_EQ(minutes["window_min"][row], std::to_string(d.spec.window_min));
            EXPECT_EQ(minutes["minute"][row], std::to_string(m));
            expect_written(minutes["base_mw"][row], d.base_mw[m], "base_mw");
            expect_written(minutes["dispatched_mw"][row], d.dispatched_mw[m], "dispatched_mw");
            expect_written(minutes["delta_mw"][row], d.dispatched_mw[m] - d.base_mw[m], "delta_mw");
            expect_written(minutes["delta_se_mw"][row], d.delta_se_mw[m], "delta_se_mw");
        }
    EXPECT_EQ(row, minutes["minute"].size());
    auto products = cells_by_column(table_text(output_table("products.csv"), context));
    ASSERT_EQ(products["product"].size(), r.products.size());
    for (std::size_t i = 0; i < r.products.size(); ++i) {
        const ProductResult& p = r.products[i];
        EXPECT_EQ(products["product"][i], in.products[p.product].name);
        EXPECT_EQ(products["direction"][i], direction_kind(p.direction).name);
        EXPECT_EQ(products["criterion"][i], p.criterion);
        EXPECT_EQ(products["criterion"][i], "not_resolvable") << "fcr's 30 s activation";
        EXPECT_EQ(products["binding_start_min"][i], std::to_string(p.binding_start_min));
        expect_written(products["qualified_mw"][i], p.qualified_mw, "qualified_mw");
        expect_written(products["firm_lo_mw"][i], p.firm_lo_mw, "firm_lo_mw");
        expect_written(products["rebound_peak_mw"][i], p.rebound_peak_mw, "rebound_peak_mw");
    }
}

// events.csv and activation.csv hold each field of the results under the column of its
// name: a writer with two columns swapped, or a difference of the wrong sign, fails here.
TEST(OutputTables, BatteryTablesHoldEachFigureUnderItsColumn) {
    const Scenario s = with_dispatch();
    const Inputs in = load_inputs(s);
    ModelRun r = run_model(s, in, kernels::select_kernel(""));
    ASSERT_EQ(r.batteries.size(), 1u);
    // In this run the SPEC battery's minute limit binds the refined u_down in every hour (the
    // two are equal): the refined figures moved off the SPEC's, so that a column written from
    // the other battery shows.
    for (BatteryHour* h :
         {r.batteries[0].refined.hours.data(), r.batteries[0].refined_lo.hours.data(),
          r.batteries[0].refined_hi.hours.data()})
        for (std::size_t i = 0; i < 24; ++i)
            for (double BatteryHour::*f : {&BatteryHour::u_up_mw, &BatteryHour::u_down_mw,
                                           &BatteryHour::e_up_mwh, &BatteryHour::e_down_mwh})
                h[i].*f = 0.5 * h[i].*f + 0.25;
    const TableContext context{s, in, r, {1, 1, "reference", 0.0}};
    auto rows = cells_by_column(table_text(output_table("battery.csv"), context));
    ASSERT_EQ(rows["area"].size(), 24u);
    using H = BatteryHour;
    const std::vector<std::pair<std::string, double H::*>> fields{{"p_base_mw", &H::p_base_mw},
                                                                  {"u_up_mw", &H::u_up_mw},
                                                                  {"u_down_mw", &H::u_down_mw},
                                                                  {"e_up_mwh", &H::e_up_mwh},
                                                                  {"e_down_mwh", &H::e_down_mwh}};
    const AreaBattery& b = r.batteries[0];
    for (std::size_t h = 0; h < 24; ++h) {
        EXPECT_EQ(rows["area"][h], "Sicily");
        EXPECT_EQ(rows["month"][h], "8");
        EXPECT_EQ(rows["hour"][h], std::to_string(h));
        EXPECT_NEAR(test::csv_number(rows["alpha_per_h"][h]), b.value.alpha_per_h, 5e-9);
        for (const auto& [name, field] : fields) {
            const std::string stem = name.substr(0, name.rfind('_'));
            const std::string unit = name.substr(name.rfind('_'));
            expect_written(rows[name][h], b.value.hours[h].*field, name);
            expect_written(rows[stem + "_lo" + unit][h], b.lo.hours[h].*field, stem + "_lo");
            expect_written(rows[stem + "_hi" + unit][h], b.hi.hours[h].*field, stem + "_hi");
            if (name == "p_base_mw") continue;  // the refined battery has the same base
            const std::string refined = stem + "_refined";
            expect_written(rows[refined + unit][h], b.refined.hours[h].*field, refined);
            expect_written(rows[refined + "_lo" + unit][h], b.refined_lo.hours[h].*field,
                           refined + "_lo");
            expect_written(rows[refined + "_hi" + unit][h], b.refined_hi.hours[h].*field,
                           refined + "_hi");
        }
    }
    // The check: one row per direction and window, over the run's dispatches of it.
    auto check = cells_by_column(table_text(output_table("battery_check.csv"), context));
    ASSERT_FALSE(check["area"].empty());
    for (std::size_t i = 0; i < check["area"].size(); ++i) {
        const int window = std::stoi(check["window_min"][i]);
        // Each battery's figures under its own columns (the SPEC's, then "refined_").
        for (const auto& [prefix, bid] :
             {std::pair{std::string(), &DispatchResult::battery_mw},
              std::pair{std::string("refined_"), &DispatchResult::battery_refined_mw}}) {
            int dispatches = 0, ratios = 0, over = 0;
            double sum = 0.0, lowest = INFINITY, highest = -INFINITY;
            for (const DispatchResult& d : r.dispatches) {
                if (direction_kind(d.spec.direction).name != check["direction"][i] ||
                    d.spec.window_min != window)
                    continue;
                ++dispatches;
                over += d.*bid > d.firm_lo_mw;
                if (d.firm_mw <= 0.0) continue;
                ++ratios;
                sum += d.*bid / d.firm_mw;
                lowest = std::min(lowest, d.*bid / d.firm_mw);
                highest = std::max(highest, d.*bid / d.firm_mw);
            }
            SCOPED_TRACE(prefix + check["direction"][i] + " " + check["window_min"][i]);
            ASSERT_GT(dispatches, 0);
            EXPECT_EQ(check["dispatches"][i], std::to_string(dispatches));
            EXPECT_EQ(check["ratios"][i], std::to_string(ratios));
            ASSERT_GT(ratios, 0);
            expect_written(check[prefix + "mean_ratio"][i], sum / ratios, "mean_ratio");
            expect_written(check[prefix + "min_ratio"][i], lowest, "min_ratio");
            expect_written(check[prefix + "max_ratio"][i], highest, "max_ratio");
            expect_written(check[prefix + "over_promise_share"][i], double(over) / dispatches,
                           "over_promise_share");
        }
    }
}

TEST(OutputTables, EventTablesHoldEachResultUnderItsColumn) {
    const Scenario s = with_events();
    const Inputs& in = test::paper_inputs();
    const ModelRun r = run_model(s, in, kernels::select_kernel(""));
    const TableContext context{s, in, r, {1, 1, "reference", 0.0}};
    auto events = cells_by_column(table_text(output_table("events.csv"), context));
    ASSERT_EQ(events["area"].size(), r.events.size());
    const std::vector<std::pair<std::string, std::function<double(const EventResult&)>>> fields{
        {"potential_mw", [](const EventResult& e) { return e.potential_mw; }},
        {"delivered_mw", [](const EventResult& e) { return e.delivered_mw; }},
        {"delivered_lo_mw", [](const EventResult& e) { return e.delivered_lo_mw; }},
        {"delivered_hi_mw", [](const EventResult& e) { return e.delivered_hi_mw; }},
        {"delivered_corrected_mw", [](const EventResult& e) { return e.delivered_corrected_mw; }},
        {"delivered_mean_mw", [](const EventResult& e) { return e.delivered_mean_mw; }},
        {"window_energy_mwh", [](const EventResult& e) { return e.window_energy_mwh; }},
        {"rebound_peak_mw", [](const EventResult& e) { return e.rebound_peak_mw; }},
        {"rebound_energy_mwh", [](const EventResult& e) { return e.rebound_energy_mwh; }},
        {"recovery_min", [](const EventResult& e) { return double(e.recovery_min); }},
        {"net_energy_mwh", [](const EventResult& e) { return e.net_energy_mwh; }},
        {"cold_share_base", [](const EventResult& e) { return e.cold_share_base; }},
        {"cold_share_event", [](const EventResult& e) { return e.cold_share_event; }},
        {"month", [](const EventResult& e) { return double(e.month); }},
        {"start_min", [](const EventResult& e) { return double(e.spec.start_min); }},
        {"window_min", [](const EventResult& e) { return double(e.spec.window_min); }},
    };
    for (std::size_t i = 0; i < r.events.size(); ++i) {
        const EventResult& e = r.events[i];
        EXPECT_EQ(events["area"][i], s.run().areas[e.area]);
        EXPECT_EQ(events["direction"][i], direction_kind(e.spec.direction).name);
        for (const auto& [name, field] : fields)
            expect_written(events[name][i], field(e), name + ", event " + std::to_string(i));
    }
    auto minutes = cells_by_column(table_text(output_table("activation.csv"), context));
    std::size_t row = 0;
    for (const EventResult& e : r.events)
        for (std::size_t m = 0; m < e.base_mw.size(); ++m, ++row) {
            ASSERT_LT(row, minutes["minute"].size());
            EXPECT_EQ(minutes["window_min"][row], std::to_string(e.spec.window_min));
            EXPECT_EQ(minutes["minute"][row], std::to_string(m));
            expect_written(minutes["base_mw"][row], e.base_mw[m], "base_mw");
            expect_written(minutes["event_mw"][row], e.event_mw[m], "event_mw");
            expect_written(minutes["delta_mw"][row], e.event_mw[m] - e.base_mw[m], "delta_mw");
            expect_written(minutes["delta_se_mw"][row], e.delta_se_mw[m], "delta_se_mw");
        }
    EXPECT_EQ(row, minutes["minute"].size());
}

// Every 95 % interval of a run's tables contains the bias-corrected estimate written beside it
// (docs/model.md §16, §19), read back by column name from the tables a run writes. The paper's
// estimates (flex_mw, delivered_mw) are not centred on the interval: some flex_mw of this run
// lie outside theirs, and delivered_mw differs from the corrected value, so a table
// that wrote the paper's estimate under the corrected column fails here.
TEST(OutputTables, EveryIntervalContainsTheCorrectedEstimateBesideIt) {
    Scenario s = with_events();
    s.run().heaters = 640;  // 10 blocks: 10 replicas
    const Inputs& in = test::paper_inputs();
    const ModelRun r = run_model(s, in, kernels::select_kernel(""));
    const TableContext context{s, in, r, {1, 1, "reference", 0.0}};
    struct Checked {
        const char* table;
        const char *paper, *corrected, *lo, *hi;
    };
    for (const Checked& c :
         {Checked{"flexibility.csv", "flex_mw", "flex_corrected_mw", "flex_lo_mw", "flex_hi_mw"},
          Checked{"events.csv", "delivered_mw", "delivered_corrected_mw", "delivered_lo_mw",
                  "delivered_hi_mw"}}) {
        auto cells = cells_by_column(table_text(output_table(c.table), context));
        ASSERT_FALSE(cells[c.corrected].empty()) << c.table;
        int paper_outside = 0, paper_differs = 0;
        for (std::size_t i = 0; i < cells[c.corrected].size(); ++i) {
            const double lo = test::csv_number(cells[c.lo][i]),
                         hi = test::csv_number(cells[c.hi][i]);
            const double corrected = test::csv_number(cells[c.corrected][i]);
            const double paper = test::csv_number(cells[c.paper][i]);
            EXPECT_LE(lo, corrected) << c.table << " row " << i + 2;
            EXPECT_LE(corrected, hi) << c.table << " row " << i + 2;
            paper_outside += paper < lo || paper > hi;
            paper_differs += paper != corrected;
        }
        EXPECT_GT(paper_differs, 0) << c.table;
        if (c.table == std::string("flexibility.csv")) {
            EXPECT_GT(paper_outside, 0);
        }
    }
}

// The Python module's files are those a run writes: every table of the registry the scenario
// has, in order, with the bytes the command line would write.
TEST(OutputTables, RunFilesAreTheTablesARunWrites) {
    const Inputs& in = test::paper_inputs();
    for (const Scenario& s : {test::small_paper_scenario(128, 200, {2}), with_events()}) {
        const ModelRun r = run_model(s, in, kernels::select_kernel(""));
        const RunInfo info{1, 1, "reference", 0.0};
        const std::vector<RunFile> files = run_files(s, in, r, info);
        const std::vector<const OutputTable*> tables = output_tables_for(s);
        ASSERT_EQ(files.size(), tables.size());
        for (std::size_t i = 0; i < files.size(); ++i) {
            EXPECT_EQ(files[i].name, tables[i]->name);
            EXPECT_EQ(files[i].text, table_text(*tables[i], {s, in, r, info})) << files[i].name;
        }
    }
}

TEST(OutputTables, NamesAreUniqueAndHelpListsEvery) {
    const std::string help = output_tables_help();
    std::set<std::string_view> names;
    for (const OutputTable& t : output_tables()) {
        EXPECT_TRUE(names.insert(t.name).second) << t.name;
        EXPECT_NE(help.find(t.name), std::string::npos) << t.name;
    }
}

TEST(CsvWrite, QuotesCellsWithCommasQuotesAndLineBreaks) {
    EXPECT_EQ(csv_cell("Sicily"), "Sicily");
    EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
    EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(csv_cell("cr\r"), "\"cr\r\"");
    EXPECT_EQ(csv_cell(""), "");
}

}  // namespace
}  // namespace ewhflex
