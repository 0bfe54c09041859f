// load_scenario on the paper's file and on broken TOML snippets: every InputError names the
// scenario file and the line of the offending key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "data_table.hpp"
#include "demand_table.hpp"
#include "flexibility_table.hpp"
#include "room_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

using test::expect_input_error;
using test::TempDir;

TEST(Scenario, PaperFile) {
    const Scenario s = load_scenario(default_scenario_path());
    EXPECT_EQ(s.file, default_scenario_path());
    EXPECT_EQ(s.run().seed, 20200101u);
    EXPECT_EQ(s.run().heaters, 100000);
    EXPECT_EQ(s.run().t0min_profiles, 500000);
    EXPECT_EQ(s.run().warmup_days, 2);
    EXPECT_EQ(s.run().measured_days, 1);
    EXPECT_EQ(s.run().months, (std::vector<int>{2, 5, 8, 11}));
    EXPECT_EQ(s.run().areas, (std::vector<std::string>{"Sicily", "Italy"}));
    EXPECT_EQ(s.thermal().desired_temp_c, 40.0);
    EXPECT_EQ(s.thermal().base_setpoint_c, 65.0);
    EXPECT_EQ(s.thermal().max_temp_c, 75.0);
    EXPECT_EQ(s.thermal().deadband_c, 5.0);
    EXPECT_EQ(s.thermal().half_band_c(), 2.5);
    EXPECT_EQ(s.demand().daily_volume_l, 142.0);
    EXPECT_EQ(s.demand().draw_min_duration_min, 1);
    EXPECT_EQ(s.demand().draw_max_duration_min, 10);
    EXPECT_EQ(s.demand().draw_min_flow_lpm, 4.0);
    EXPECT_EQ(s.demand().draw_max_flow_lpm, 12.0);
    EXPECT_EQ(s.room().cooled_share, 0.30);
    EXPECT_EQ(s.room().room_min_c.lo, 18.0);
    EXPECT_EQ(s.room().room_min_c.hi, 20.0);
    EXPECT_EQ(s.room().room_max_c.lo, 24.0);
    EXPECT_EQ(s.room().room_max_c.hi, 26.0);
    EXPECT_EQ(s.flexibility().windows_min, (std::vector<int>{15, 30, 45, 60}));
    EXPECT_EQ(s.flexibility().start_step_min, 15);
    EXPECT_EQ(s.water().step_s, 60.0);
    EXPECT_EQ(s.water().water_specific_heat, 4186.0);
    EXPECT_EQ(s.water().water_density, 1.0);
    // Data paths resolved against the scenario's folder, and present.
    for (const auto& p : {s.data().classes_csv, s.data().areas_csv, s.data().ambient_csv,
                          s.data().cold_water_csv, s.data().hot_water_share_csv})
        EXPECT_TRUE(std::filesystem::is_regular_file(p)) << p;
    EXPECT_EQ(s.data().hot_water_share_csv.filename(), "en12831_3_zero_01_05.csv");
}

TEST(Scenario, MinimalFileTakesTheDefaults) {
    TempDir dir;
    const auto file = dir.write("s.toml", "[run]\nheaters = 640\n");
    const Scenario s = load_scenario(file);
    EXPECT_EQ(s.run().heaters, 640);
    EXPECT_EQ(s.run().months, (std::vector<int>{2, 5, 8, 11}));
    EXPECT_TRUE(std::filesystem::is_regular_file(s.data().classes_csv));
}

// A Scenario holds its tables behind a pointer: a copy, an assignment (onto the built-in
// defaults, which have no file and no sources) and a self-assignment each carry the file, the
// sources and the tables, and a copy's tables are its own. Loading alone cannot see this: the
// loaded scenario is returned without a copy.
TEST(Scenario, CopiesAndAssignmentsCarryTheFileTheSourcesAndTheTables) {
    TempDir dir;
    const auto file = dir.write("s.toml", "[run]\nheaters = 640\n\n[room]\ncooled_share = 0.5\n");
    const Scenario loaded = load_scenario(file);
    const auto expect_loaded = [&](const Scenario& s, const std::string& what) {
        SCOPED_TRACE(what);
        EXPECT_EQ(s.file, file);
        EXPECT_EQ(s.source_of("run.heaters").where, file.string());
        EXPECT_EQ(s.source_of("run.heaters").line, 2);
        EXPECT_EQ(s.source_of("room.cooled_share").line, 5);
        EXPECT_EQ(s.run().heaters, 640);
        EXPECT_EQ(s.room().cooled_share, 0.5);
    };
    expect_loaded(loaded, "loaded");
    Scenario copy(loaded);
    expect_loaded(copy, "copy");
    Scenario assigned;
    assigned = loaded;
    expect_loaded(assigned, "assigned");
    const Scenario& same = assigned;
    assigned = same;
    expect_loaded(assigned, "assigned to itself");
    copy.run().heaters = 64;
    assigned.room().cooled_share = 0.1;
    expect_loaded(loaded, "the original after its copies changed");
}

// Loads `toml` from a temp file and expects an InputError that names the file and `line`.
void expect_scenario_error(const std::string& toml, int line,
                           std::initializer_list<std::string> fragments) {
    TempDir dir;
    const auto file = dir.write("bad.toml", toml);
    const std::string message = expect_input_error([&] { load_scenario(file); }, fragments);
    EXPECT_NE(message.find(file.string() + ":" + std::to_string(line) + ":"), std::string::npos)
        << "expected '" << file.string() << ":" << line << ":' in: " << message;
}

TEST(ScenarioErrors, UnknownKeySuggestsTheNearestOne) {
    expect_scenario_error("[run]\nseed = 1\nheatrs = 5\n", 3, {"heatrs", "did you mean 'heaters'"});
}

TEST(ScenarioErrors, UnknownTableSuggestsTheNearestOne) {
    expect_scenario_error("[run]\nseed = 1\n\n[thermall]\ndeadband_c = 5.0\n", 4,
                          {"thermall", "did you mean 'thermal'"});
}

TEST(ScenarioErrors, WrongType) {
    expect_scenario_error("[run]\nheaters = \"many\"\n", 2, {"run.heaters", "whole number"});
    expect_scenario_error("[run]\nheaters = 12.5\n", 2, {"run.heaters", "whole number"});
    expect_scenario_error("[thermal]\ndeadband_c = \"wide\"\n", 2,
                          {"thermal.deadband_c", "number"});
    expect_scenario_error("[run]\nareas = \"Sicily\"\n", 2, {"run.areas", "array"});
}

TEST(ScenarioErrors, MonthOutOfRange) {
    expect_scenario_error("[run]\nmonths = [2, 13]\n", 2, {"run.months", "13"});
    expect_scenario_error("[run]\nmonths = [0]\n", 2, {"run.months", "0"});
}

TEST(ScenarioErrors, WindowOutOfRange) {
    expect_scenario_error("[flexibility]\nwindows_min = [15, 0]\n", 2,
                          {"flexibility.windows_min", "0", "1 to 180"});
    expect_scenario_error("[flexibility]\nwindows_min = [181]\n", 2,
                          {"flexibility.windows_min", "181", "1 to 180"});
}

TEST(ScenarioErrors, NoHeaters) {
    expect_scenario_error("[run]\nheaters = 0\n", 2, {"run.heaters", "0", "out of range"});
}

TEST(ScenarioErrors, ZeroDeadband) {
    expect_scenario_error("[thermal]\ndeadband_c = 0\n", 2, {"thermal.deadband_c", "out of range"});
}

TEST(ScenarioErrors, DataFileNotFound) {
    expect_scenario_error("[data]\nclasses = \"no_such_classes.csv\"\n", 2,
                          {"data.classes", "no_such_classes.csv", "not found"});
}

TEST(ScenarioErrors, BaseSetPointAboveMaxOcSetPoint) {
    // 73 > T_max - Delta = 72.5: the base-OC would sit above the max-OC.
    expect_scenario_error("[run]\nseed = 1\n[thermal]\nbase_setpoint_c = 73.0\n", 4,
                          {"base_setpoint_c", "72.5"});
}

// Each cross-parameter rule of validate_scenario at its boundary (accepted) and just beyond
// it (refused, naming the key): T* < base - Delta, base <= T_max - Delta, the room intervals
// ordered, a start step dividing the day (a value listed twice is the reader's:
// ScenarioParams.EveryListRefusesEmptyAndRepeatedValues).
TEST(ScenarioErrors, CrossRulesAtAndJustBeyondTheirBoundaries) {
    const Scenario paper = test::paper_scenario();  // Delta = 2.5, base 65, T_max 75
    const auto refused = [](const Scenario& s, const std::string& key) {
        expect_input_error([&] { validate_scenario(s); }, {key});
    };
    Scenario s = paper;
    s.thermal().base_setpoint_c = 72.5;
    EXPECT_NO_THROW(validate_scenario(s));
    s.thermal().base_setpoint_c = std::nextafter(72.5, 100.0);
    refused(s, "thermal.base_setpoint_c");

    s = paper;
    s.thermal().desired_temp_c = std::nextafter(62.5, 0.0);
    EXPECT_NO_THROW(validate_scenario(s));
    s.thermal().desired_temp_c = 62.5;
    refused(s, "thermal.desired_temp_c");

    s = paper;
    s.room().room_min_c = {18.0, 24.0};  // touches room.max_temp_c's low end
    EXPECT_NO_THROW(validate_scenario(s));
    s.room().room_min_c.hi = std::nextafter(24.0, 100.0);
    refused(s, "room.min_temp_c");

    s = paper;
    for (int step : {1, 16, 45, 1440}) {
        s.flexibility().start_step_min = step;
        EXPECT_NO_THROW(validate_scenario(s)) << step;
    }
    for (int step : {7, 17, 1439}) {
        s.flexibility().start_step_min = step;
        refused(s, "flexibility.start_step_min");
    }
}

TEST(ScenarioErrors, InvalidToml) {
    expect_scenario_error("[run]\nseed = 1\nheaters = = 3\n", 3, {"not valid TOML"});
}

TEST(ScenarioErrors, MissingFile) {
    expect_input_error([] { load_scenario("/nonexistent/ewhflex/scenario.toml"); },
                       {"/nonexistent/ewhflex/scenario.toml", "not found"});
}

}  // namespace
}  // namespace ewhflex
