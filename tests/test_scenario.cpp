// load_scenario on the paper's file and on broken TOML snippets: every InputError names the
// scenario file and the line of the offending key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using test::expect_input_error;
using test::TempDir;

TEST(Scenario, PaperFile) {
    const Scenario s = load_scenario(default_scenario_path());
    EXPECT_EQ(s.file, default_scenario_path());
    EXPECT_EQ(s.seed, 20200101u);
    EXPECT_EQ(s.heaters, 100000);
    EXPECT_EQ(s.t0min_profiles, 500000);
    EXPECT_EQ(s.warmup_days, 2);
    EXPECT_EQ(s.measured_days, 1);
    EXPECT_EQ(s.months, (std::vector<int>{2, 5, 8, 11}));
    EXPECT_EQ(s.areas, (std::vector<std::string>{"Sicily", "Italy"}));
    EXPECT_EQ(s.desired_temp_c, 40.0);
    EXPECT_EQ(s.base_setpoint_c, 65.0);
    EXPECT_EQ(s.max_temp_c, 75.0);
    EXPECT_EQ(s.deadband_c, 5.0);
    EXPECT_EQ(s.half_band_c(), 2.5);
    EXPECT_EQ(s.daily_volume_l, 142.0);
    EXPECT_EQ(s.draw_min_duration_min, 1);
    EXPECT_EQ(s.draw_max_duration_min, 10);
    EXPECT_EQ(s.draw_min_flow_lpm, 4.0);
    EXPECT_EQ(s.draw_max_flow_lpm, 12.0);
    EXPECT_EQ(s.cooled_share, 0.30);
    EXPECT_EQ(s.room_min_c.lo, 18.0);
    EXPECT_EQ(s.room_min_c.hi, 20.0);
    EXPECT_EQ(s.room_max_c.lo, 24.0);
    EXPECT_EQ(s.room_max_c.hi, 26.0);
    EXPECT_EQ(s.windows_min, (std::vector<int>{15, 30, 45, 60}));
    EXPECT_EQ(s.start_step_min, 15);
    EXPECT_EQ(s.step_s, 60.0);
    EXPECT_EQ(s.water_specific_heat, 4186.0);
    EXPECT_EQ(s.water_density, 1.0);
    // Data paths resolved against the scenario's folder, and present.
    for (const auto& p :
         {s.classes_csv, s.areas_csv, s.ambient_csv, s.cold_water_csv, s.hot_water_share_csv})
        EXPECT_TRUE(std::filesystem::is_regular_file(p)) << p;
    EXPECT_EQ(s.hot_water_share_csv.filename(), "en12831_3_zero_01_05.csv");
}

TEST(Scenario, MinimalFileTakesTheDefaults) {
    TempDir dir;
    const auto file = dir.write("s.toml", "[run]\nheaters = 640\n");
    const Scenario s = load_scenario(file);
    EXPECT_EQ(s.heaters, 640);
    EXPECT_EQ(s.months, (std::vector<int>{2, 5, 8, 11}));
    EXPECT_TRUE(std::filesystem::is_regular_file(s.classes_csv));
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
    s.base_setpoint_c = 72.5;
    EXPECT_NO_THROW(validate_scenario(s));
    s.base_setpoint_c = std::nextafter(72.5, 100.0);
    refused(s, "thermal.base_setpoint_c");

    s = paper;
    s.desired_temp_c = std::nextafter(62.5, 0.0);
    EXPECT_NO_THROW(validate_scenario(s));
    s.desired_temp_c = 62.5;
    refused(s, "thermal.desired_temp_c");

    s = paper;
    s.room_min_c = {18.0, 24.0};  // touches room.max_temp_c's low end
    EXPECT_NO_THROW(validate_scenario(s));
    s.room_min_c.hi = std::nextafter(24.0, 100.0);
    refused(s, "room.min_temp_c");

    s = paper;
    for (int step : {1, 16, 45, 1440}) {
        s.start_step_min = step;
        EXPECT_NO_THROW(validate_scenario(s)) << step;
    }
    for (int step : {7, 17, 1439}) {
        s.start_step_min = step;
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
