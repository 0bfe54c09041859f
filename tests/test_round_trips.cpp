// Round trips with a non-trivial value in every field: a scenario whose every parameter is
// moved off the paper's value at once, [activation] on (its starts as a list, then as a
// step), is written to run.json and read back from run.json's "scenario" as a scenario file:
// every parameter comes back exactly, and so does whether the run had events.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "activation_table.hpp"
#include "dispatch_table.hpp"
#include "model_run.hpp"
#include "param_values.hpp"
#include "result_tables.hpp"
#include "scenario.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

// The paper's scenario with events, every parameter it holds nudged (param_values.hpp): each
// differs from the paper's, and the whole passes validate_scenario.
Scenario every_parameter_moved(const test::TempDir& dir, bool stepped) {
    const Scenario& paper = test::paper_scenario();
    Scenario s = test::with_events(paper, 300, 45, 120);
    s.activation().activation_start_min = {1000, 300};
    s.activation().activation_ramp_min = 5;
    s.activation().activation_release_min = 7;
    s.dispatch().present = true;
    s.dispatch().dispatch_start_min = {1200, 60};
    s.dispatch().dispatch_windows_min = {30, 90};
    s.dispatch().dispatch_horizon_min = 300;
    if (stepped) {
        s.activation().activation_start_min.clear();
        s.activation().activation_start_step_min = 359;  // nudged to 360, which divides the day
        s.dispatch().dispatch_start_min.clear();
        s.dispatch().dispatch_start_step_min = 179;  // nudged to 180
    }
    for (const ScenarioParam& p : scenario_params())
        if (scenario_holds(p, s)) s = test::nudged(p, s, test::products_scenario(), dir.path());
    return s;
}

// The "scenario" object of run.json written back as a scenario file: one table per object,
// one key per member, the JSON values as TOML values (numbers, strings, arrays of them).
std::string as_toml(const nlohmann::json& scenario) {
    std::string out;
    for (const auto& [table, keys] : scenario.items()) {
        if (!keys.is_object() || table == "constants") continue;
        out += "[" + table + "]\n";
        for (const auto& [key, value] : keys.items()) out += key + " = " + value.dump() + "\n";
    }
    return out;
}

// The resolved parameters but the name of the file they were read from.
nlohmann::json without_file(const std::string& resolved) {
    nlohmann::json j = nlohmann::json::parse(resolved);
    j.erase("file");
    return j;
}

TEST(RoundTrips, EveryParameterThroughRunJsonAndBack) {
    const Scenario& paper = test::paper_scenario();
    for (bool stepped : {false, true}) {
        SCOPED_TRACE(stepped ? "starts as a step" : "starts as a list");
        test::TempDir dir;
        const Scenario s = every_parameter_moved(dir, stepped);
        ASSERT_NO_THROW(validate_scenario(s));
        int held = 0;
        for (const ScenarioParam& p : scenario_params()) {
            if (!scenario_holds(p, s)) continue;
            ++held;
            EXPECT_NE(param_value_json(p, s), param_value_json(p, paper))
                << p.name() << " was not moved";
        }
        // One of the two start keys of [activation] and of [dispatch].
        ASSERT_EQ(held, int(scenario_params().size()) - 2);
        const auto j =
            nlohmann::json::parse(run_json(s, test::paper_inputs(), ModelRun{}, {1, 1, "x", 0}));
        const auto file = dir.write("from_run_json.toml", as_toml(j["scenario"]));
        Scenario back;
        ASSERT_NO_THROW(back = read_scenario_table(parse_toml_file(file), file));
        EXPECT_NO_THROW(validate_scenario(back));
        EXPECT_TRUE(back.activation().present);
        EXPECT_EQ(back.activation().activation_starts(), s.activation().activation_starts());
        for (const ScenarioParam& p : scenario_params()) {
            EXPECT_EQ(scenario_holds(p, back), scenario_holds(p, s)) << p.name();
            if (scenario_holds(p, s)) {
                EXPECT_EQ(param_value_json(p, back), param_value_json(p, s)) << p.name();
            }
        }
        EXPECT_EQ(without_file(resolved_parameters_json(back)),
                  without_file(resolved_parameters_json(s)));
    }
    // Without events run.json has no [activation], and reads back as a scenario without it.
    test::TempDir dir;
    const auto j =
        nlohmann::json::parse(run_json(paper, test::paper_inputs(), ModelRun{}, {1, 1, "x", 0}));
    const auto file = dir.write("plain.toml", as_toml(j["scenario"]));
    const Scenario back = read_scenario_table(parse_toml_file(file), file);
    EXPECT_FALSE(back.activation().present);
    EXPECT_EQ(without_file(resolved_parameters_json(back)),
              without_file(resolved_parameters_json(paper)));
    // A run with events is another run than the same scenario without them.
    EXPECT_NE(run_fingerprint(test::with_events(paper, 300, 45, 120), test::paper_inputs()),
              run_fingerprint(paper, test::paper_inputs()));
}

}  // namespace
}  // namespace ewhflex
