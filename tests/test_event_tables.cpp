// The event tables against each other and against single-event runs, on a real small run
// (docs/model.md §10 and §19): events.csv's potential is flexibility.csv's ΔP± for the same
// area, month, direction, start and window; activation.csv's minutes integrate to events.csv's
// delivered power, energies and rebound; and the rows of a run with several directions,
// starts and windows come in the documented order (area, month, direction as listed, start
// ascending, window as listed), each row the one a run of that event alone writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "activation_table.hpp"
#include "condition_kinds.hpp"
#include "model_run.hpp"
#include "output_tables.hpp"
#include "result_tables.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

// Rows of a CSV table (no quoted cells), each a map from column name to cell.
using Row = std::map<std::string, std::string>;
std::vector<Row> rows_of(const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    std::vector<std::string> names;
    std::getline(lines, line);
    for (std::istringstream cells(line); std::getline(cells, names.emplace_back(), ',');) {
    }
    names.pop_back();
    std::vector<Row> rows;
    while (std::getline(lines, line)) {
        std::istringstream cells(line);
        Row& row = rows.emplace_back();
        for (const std::string& name : names) std::getline(cells, row[name], ',');
        row["line"] = line;
    }
    return rows;
}

std::string key_of(const Row& r) {
    return r.at("area") + "," + r.at("month") + "," + r.at("direction") + "," + r.at("start_min") +
           "," + r.at("window_min");
}

std::string text_of(const char* table, const Scenario& s, const ModelRun& r) {
    return table_text(output_table(table), {s, test::paper_inputs(), r, {1, 1, "reference", 0}});
}

// Two areas and two months; the down direction listed first, windows not ascending, starts
// given out of order, one window passing midnight. Windows and starts lie on flexibility's
// grid (every 15 minutes, windows of 15 .. 60), so that each event has its ΔP± point.
Scenario several_events() {
    Scenario s = test::small_paper_scenario(256, 200, {8, 2});
    s.activation().present = true;
    s.activation().activation_directions = {"down", "up"};
    s.activation().activation_start_min = {1410, 600};
    s.activation().activation_start_step_min = 0;
    s.activation().activation_windows_min = {60, 30};
    s.activation().activation_horizon_min = 45;
    return s;
}

const ModelRun& several_run() {
    static const ModelRun r =
        run_model(several_events(), test::paper_inputs(), kernels::select_kernel(""));
    return r;
}

TEST(EventTables, PotentialIsFlexibilitysDeltaPOfTheSameWindow) {
    const Scenario s = several_events();
    const ModelRun& r = several_run();
    std::map<std::string, std::string> flex;
    for (const Row& f : rows_of(text_of("flexibility.csv", s, r)))
        flex[key_of(f)] = f.at("flex_mw");
    const std::vector<Row> events = rows_of(text_of("events.csv", s, r));
    ASSERT_EQ(events.size(), 2u * 2 * 2 * 2 * 2);
    std::map<std::string, int> positive;  // per direction
    for (const Row& e : events) {
        ASSERT_TRUE(flex.contains(key_of(e))) << key_of(e);
        EXPECT_EQ(e.at("potential_mw"), flex[key_of(e)]) << key_of(e);
        positive[e.at("direction")] += test::csv_number(e.at("potential_mw")) > 0.0;
    }
    // Potentials of zero would compare nothing.
    EXPECT_GE(positive["up"], 4);
    EXPECT_GE(positive["down"], 4);
}

// Printed with 6 decimals: each cell within 5e-7 of its value; a sum of n cells / 60 within
// n 5e-7 / 60 of the sum of the values.
constexpr double CELL = 5e-7 * (1 + 1e-9);

TEST(EventTables, ActivationMinutesIntegrateToTheEventsEnergies) {
    const Scenario s = several_events();
    const ModelRun& r = several_run();
    std::map<std::string, std::vector<Row>> minutes;
    for (const Row& m : rows_of(text_of("activation.csv", s, r))) minutes[key_of(m)].push_back(m);
    int rebounds = 0;
    for (const Row& e : rows_of(text_of("events.csv", s, r))) {
        SCOPED_TRACE(key_of(e));
        const std::vector<Row>& rows = minutes[key_of(e)];
        const int window = std::stoi(e.at("window_min"));
        ASSERT_EQ(rows.size(), std::size_t(window + s.activation().activation_horizon_min));
        const double sign = e.at("direction") == "up" ? 1.0 : -1.0;
        double delivered = INFINITY, window_mwh = 0, peak = 0, rebound_mwh = 0, net_mwh = 0;
        for (std::size_t t = 0; t < rows.size(); ++t) {
            ASSERT_EQ(rows[t].at("minute"), std::to_string(t));
            const double delta = test::csv_number(rows[t].at("delta_mw"));
            EXPECT_NEAR(
                delta,
                test::csv_number(rows[t].at("event_mw")) - test::csv_number(rows[t].at("base_mw")),
                3 * CELL);
            net_mwh += delta / 60;
            if (int(t) < window) {
                delivered = std::min(delivered, sign * delta);
                window_mwh += sign * delta / 60;
            } else {
                peak = std::max(peak, -sign * delta);
                rebound_mwh += std::max(0.0, -sign * delta) / 60;
            }
        }
        const double n = double(rows.size());
        EXPECT_NEAR(test::csv_number(e.at("delivered_mw")), delivered, 2 * CELL);
        EXPECT_NEAR(test::csv_number(e.at("window_energy_mwh")), window_mwh,
                    CELL + window * CELL / 60);
        EXPECT_NEAR(test::csv_number(e.at("delivered_mean_mw")), window_mwh * 60 / window,
                    3 * CELL);
        EXPECT_NEAR(test::csv_number(e.at("rebound_peak_mw")), peak, 2 * CELL);
        EXPECT_NEAR(test::csv_number(e.at("rebound_energy_mwh")), rebound_mwh,
                    CELL + n * CELL / 60);
        EXPECT_NEAR(test::csv_number(e.at("net_energy_mwh")), net_mwh, CELL + n * CELL / 60);
        rebounds += peak > 0.01;
    }
    EXPECT_GT(rebounds, 0) << "no rebound: the rebound columns compared nothing";
}

// `s` with one direction, start and window of several_events().
Scenario one_event(const std::string& direction, int start, int window) {
    Scenario s = several_events();
    s.activation().activation_directions = {direction};
    s.activation().activation_start_min = {start};
    s.activation().activation_windows_min = {window};
    return s;
}

TEST(EventTables, RowsComeInTheDocumentedOrderEachTheOneOfItsEventAlone) {
    const Scenario s = several_events();
    const ModelRun& r = several_run();
    const std::vector<Row> events = rows_of(text_of("events.csv", s, r));
    const std::vector<Row> minutes = rows_of(text_of("activation.csv", s, r));
    std::size_t row = 0, minute_row = 0;
    const int horizon = s.activation().activation_horizon_min;
    for (const std::string& area : s.run().areas)
        for (int month : s.run().months)
            for (const char* direction : {"down", "up"})
                for (int start : {600, 1410})
                    for (int window : {60, 30}) {
                        ASSERT_LT(row, events.size());
                        const std::string key = area + "," + std::to_string(month) + "," +
                                                direction + "," + std::to_string(start) + "," +
                                                std::to_string(window);
                        EXPECT_EQ(key_of(events[row]), key) << "row " << row;
                        ++row;
                        for (int m = 0; m < window + horizon; ++m, ++minute_row) {
                            ASSERT_LT(minute_row, minutes.size());
                            ASSERT_EQ(key_of(minutes[minute_row]), key);
                            ASSERT_EQ(minutes[minute_row].at("minute"), std::to_string(m));
                        }
                    }
    EXPECT_EQ(row, events.size());
    EXPECT_EQ(minute_row, minutes.size());
    // Each event alone: its rows are the several-event run's rows of that event.
    std::map<std::string, std::string> line_of, minutes_of;
    for (const Row& e : events) line_of[key_of(e)] = e.at("line");
    for (const Row& m : minutes) minutes_of[key_of(m)] += m.at("line") + "\n";
    for (const char* direction : {"down", "up"})
        for (int start : {600, 1410})
            for (int window : {60, 30}) {
                const Scenario alone = one_event(direction, start, window);
                const ModelRun a =
                    run_model(alone, test::paper_inputs(), kernels::select_kernel(""));
                const std::vector<Row> own = rows_of(text_of("events.csv", alone, a));
                ASSERT_EQ(own.size(), 4u);  // two areas, two months
                for (const Row& e : own) EXPECT_EQ(e.at("line"), line_of[key_of(e)]);
                std::map<std::string, std::string> own_minutes;
                for (const Row& m : rows_of(text_of("activation.csv", alone, a)))
                    own_minutes[key_of(m)] += m.at("line") + "\n";
                for (const auto& [key, text] : own_minutes) EXPECT_EQ(text, minutes_of[key]) << key;
            }
}

}  // namespace
}  // namespace ewhflex
