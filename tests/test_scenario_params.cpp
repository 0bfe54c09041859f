// The parameter descriptors (engine/scenario/scenario_params.hpp) against every place that uses
// them: Scenario's members, the reader, the range checks, run.json, the simulation cache key, the
// sweep axes and docs/parameters.md. Every test loops over scenario_params(), so a new key
// is covered by adding its descriptor; a member without a descriptor fails MembersHaveDescriptors.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "activation_table.hpp"
#include "file_access.hpp"
#include "model_run.hpp"
#include "param_values.hpp"
#include "result_tables.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "scenario_params.hpp"
#include "scenario_tables.hpp"
#include "scenario_toml.hpp"
#include "simulation_cache.hpp"
#include "sweep.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using test::TempDir;

// The number of members of an aggregate, found by brace-initialising it with ever more
// arguments that convert to anything.
struct AnyMember {
    template <class T>
    operator T() const;
};
template <class T, class... A>
constexpr std::size_t member_count() {
    if constexpr (requires { T{A{}..., AnyMember{}}; })
        return member_count<T, A..., AnyMember>();
    else
        return sizeof...(A);
}

// The members of every table of the scenario.
template <class... Table>
constexpr std::size_t table_members(const TablesOf<Table...>*) {
    return (member_count<Table>() + ...);
}
constexpr std::size_t SCENARIO_MEMBERS = table_members(static_cast<const ScenarioTables*>(nullptr));

// Members of the tables that are not parameters: the constants of eq. (1) (not settable, but
// in the key) and whether the scenario has an [activation] and a [dispatch] table.
constexpr std::size_t NON_PARAMETER_MEMBERS = 5;

TEST(ScenarioParams, MembersHaveDescriptors) {
    std::size_t described = 0;
    for (const ScenarioParam& p : scenario_params()) described += std::size_t(p.member_count());
    EXPECT_EQ(SCENARIO_MEMBERS, described + NON_PARAMETER_MEMBERS)
        << "a Scenario member lacks its descriptor in scenario_params() (or a descriptor was "
           "added without its member)";
}

TEST(ScenarioParams, NamesAreUniqueAndDescribed) {
    std::set<std::string> names;
    for (const ScenarioParam& p : scenario_params()) {
        EXPECT_TRUE(names.insert(p.name()).second) << p.name() << " twice";
        EXPECT_FALSE(std::string(p.label).empty()) << p.name();
        EXPECT_EQ(find_scenario_param(p.name()), &p);
        if (p.has_range()) {
            EXPECT_LT(p.lo, p.hi) << p.name();
        }
    }
    EXPECT_EQ(find_scenario_param("room.no_such_key"), nullptr);
}

TEST(ScenarioParams, SchemaIsTheDescriptors) {
    std::size_t keys = 0;
    for (const auto& [table, list] : scenario_schema()) keys += list.size();
    EXPECT_EQ(keys, scenario_params().size());
    for (const ScenarioParam& p : scenario_params()) {
        const auto& list = scenario_schema().at(p.table);
        EXPECT_NE(std::find(list.begin(), list.end(), p.key), list.end()) << p.name();
    }
}

// Every key read from TOML lands in its member: the nudged value, written as TOML, reads back.
TEST(ScenarioParams, EveryKeyIsRead) {
    TempDir dir;
    const Scenario& paper = test::paper_scenario();
    for (const ScenarioParam& p : scenario_params()) {
        const Scenario want = test::nudged(p, paper, test::products_scenario(), dir.path());
        const std::string value = param_value_json(p, want);
        ASSERT_NE(value, param_value_json(p, paper)) << p.name() << ": nudge did not change it";
        const auto file =
            dir.write("s.toml", fmt::format("[{}]\n{} = {}\n", p.table, p.key, value));
        const Scenario got = read_scenario_table(parse_toml_file(file), file);
        EXPECT_EQ(param_value_json(p, got), value) << p.name();
        EXPECT_EQ(got.source_of(p.name()).line, 2) << p.name();
        // The other parameters keep their defaults.
        for (const ScenarioParam& q : scenario_params())
            if (&q != &p && q.table != std::string("data")) {
                EXPECT_EQ(param_value_json(q, got), param_value_json(q, paper))
                    << p.name() << " changed " << q.name();
            }
    }
}

// Every parameter's range, at and just beyond each bound, through the reader (TOML), which
// every override goes through too (scenario_override.hpp).
TEST(ScenarioParams, EveryRangeAtAndBeyondItsBounds) {
    TempDir dir;
    const auto read = [&](const ScenarioParam& p, const std::string& value) {
        const auto file =
            dir.write("s.toml", fmt::format("[{}]\n{} = {}\n", p.table, p.key, value));
        return read_scenario_table(parse_toml_file(file), file);
    };
    int checked = 0;
    for (const ScenarioParam& p : scenario_params()) {
        if (!p.has_range()) continue;
        ++checked;
        const bool scalar =
            !test::is_pair_param(p) && !std::holds_alternative<Field<std::vector<int>>>(p.member);
        const double below = p.lo - test::beyond_step(p, p.lo);
        const double above = p.hi + test::beyond_step(p, p.hi);
        // At the bounds: accepted and stored exactly.
        for (const auto& [a, b] :
             scalar ? std::vector<std::pair<double, double>>{{p.lo, p.lo}, {p.hi, p.hi}}
                    : std::vector<std::pair<double, double>>{{p.lo, p.hi}}) {
            const std::string text = test::toml_value(p, a, b);
            SCOPED_TRACE(p.name() + " = " + text);
            Scenario got;
            EXPECT_NO_THROW(got = read(p, text));
            const auto value = nlohmann::json::parse(param_value_json(p, got));
            const auto first = value.is_array() ? value[0] : value;
            EXPECT_EQ(first.get<double>(), a);
            if (!scalar) {
                EXPECT_EQ(value.back().get<double>(), b) << "the high end, as run.json records it";
            }
        }
        // Just beyond: refused, naming the key and its range.
        std::vector<std::pair<double, double>> outside;
        if (scalar)
            outside = {{below, below}, {above, above}};
        else
            outside = {{below, p.hi}, {p.lo, above}};
        for (const auto& [a, b] : outside) {
            const std::string text = test::toml_value(p, a, b);
            SCOPED_TRACE(p.name() + " = " + text);
            test::expect_input_error([&] { read(p, text); }, {p.name(), "expected"});
        }
        // A pair must be ordered: reversed by the smallest step is refused.
        if (test::is_pair_param(p)) {
            const std::string text = test::toml_value(p, p.lo + test::beyond_step(p, p.lo), p.lo);
            SCOPED_TRACE(p.name() + " = " + text);
            test::expect_input_error([&] { read(p, text); }, {p.name(), "low is above high"});
        }
    }
    EXPECT_GT(checked, 15);
}

// Every list parameter refuses an empty list and a value listed twice.
TEST(ScenarioParams, EveryListRefusesEmptyAndRepeatedValues) {
    TempDir dir;
    int lists = 0;
    for (const ScenarioParam& p : scenario_params()) {
        const bool ints = std::holds_alternative<Field<std::vector<int>>>(p.member);
        if (!ints && !std::holds_alternative<Field<std::vector<std::string>>>(p.member)) continue;
        ++lists;
        const std::string twice = ints ? fmt::format("[{0}, {0}]", static_cast<long long>(p.lo))
                                       : std::string(R"(["a", "a"])");
        for (const auto& [value, fragment] :
             {std::pair<std::string, std::string>{"[]", "empty"}, {twice, "twice"}}) {
            const auto file =
                dir.write("s.toml", fmt::format("[{}]\n{} = {}\n", p.table, p.key, value));
            test::expect_input_error([&] { read_scenario_table(parse_toml_file(file), file); },
                                     {p.name(), fragment});
        }
    }
    EXPECT_GE(lists, 3);
}

// docs/parameters.md documents every parameter with its range and whether it changes the
// simulation; a changed range or flag in the code must be a changed line there too.
std::string doc_row(const ScenarioParam& p) {
    const auto num = [&](double v) {
        return test::is_integer_param(p) ? std::to_string(static_cast<long long>(v))
                                         : fmt::format("{}", v);
    };
    return fmt::format("| `{}` | {} | {} | {} | {} | {} |", p.name(), p.type(),
                       p.has_range() ? num(p.lo) + " to " + num(p.hi) : "–",
                       std::string(p.unit).empty() ? "–" : p.unit, p.simulation ? "yes" : "no",
                       p.label);
}

// The scenario fuzzer's dictionary (tests/fuzz/dict/scenario.dict) holds every table and key,
// so that the fuzzer reaches each key's checks.
TEST(ScenarioParams, EveryKeyIsInTheFuzzDictionary) {
    const std::string dict =
        read_file(std::filesystem::path(EWHFLEX_SOURCE_DIR) / "tests/fuzz/dict/scenario.dict");
    for (const ScenarioParam& p : scenario_params()) {
        EXPECT_NE(dict.find(fmt::format("\n\"[{}]\"\n", p.table)), std::string::npos) << p.table;
        EXPECT_NE(dict.find(fmt::format("\n\"{}\"\n", p.key)), std::string::npos) << p.name();
    }
}

TEST(ScenarioParams, DocumentedInDocsParametersMd) {
    std::ifstream in(std::filesystem::path(EWHFLEX_SOURCE_DIR) / "docs" / "parameters.md");
    ASSERT_TRUE(in) << "docs/parameters.md not found";
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("| `", 0) == 0) rows.push_back(line);
    std::vector<std::string> want;
    for (const ScenarioParam& p : scenario_params()) want.push_back(doc_row(p));
    EXPECT_EQ(rows, want) << "expected these rows in docs/parameters.md:\n"
                          << [&] {
                                 std::string all;
                                 for (const auto& r : want) all += r + "\n";
                                 return all;
                             }();
}

// run.json's "scenario" holds every parameter the scenario holds (scenario_holds: no
// [activation] or [dispatch] without its table, one of its two start keys with it; each
// table by its own presence flag) and nothing else; "parameters" describes every parameter.
TEST(ScenarioParams, RunJsonRecordsEveryParameterAndLabel) {
    const Scenario plain = test::paper_scenario(), events = test::with_events(plain, 60, 30, 90);
    Scenario stepped = events;
    stepped.activation().activation_start_step_min = 240;
    // [dispatch] (starts every 60 min) and no [activation]; and the same from a list of starts.
    const Scenario& dispatches = test::products_scenario();
    ASSERT_TRUE(dispatches.dispatch().present && !dispatches.activation().present);
    ASSERT_GT(dispatches.dispatch().dispatch_start_step_min, 0);
    Scenario dispatches_listed = dispatches;
    dispatches_listed.dispatch().dispatch_start_step_min = 0;
    for (const Scenario* s : std::initializer_list<const Scenario*>{
             &plain, &events, &stepped, &dispatches, &dispatches_listed}) {
        const auto j =
            nlohmann::json::parse(run_json(*s, test::paper_inputs(), ModelRun{}, {1, 1, "x", 0}));
        EXPECT_EQ(j["scenario"].contains("activation"), s->activation().present);
        EXPECT_EQ(j["scenario"].contains("dispatch"), s->dispatch().present);
        for (const ScenarioParam& p : scenario_params()) {
            SCOPED_TRACE(p.name());
            const bool held =
                j["scenario"].contains(p.table) && j["scenario"][p.table].contains(p.key);
            ASSERT_EQ(held, scenario_holds(p, *s));
            if (held) {
                EXPECT_EQ(j["scenario"][p.table][p.key].dump(), param_value_json(p, *s));
            }
            const auto& d = j["parameters"][p.name()];
            EXPECT_EQ(d["label"], p.label);
            EXPECT_EQ(d["unit"], p.unit);
            EXPECT_EQ(d["simulation"], p.simulation);
        }
    }
    EXPECT_TRUE(scenario_holds(*find_scenario_param("activation.start_min"), events));
    EXPECT_FALSE(scenario_holds(*find_scenario_param("activation.start_step_min"), events));
    EXPECT_FALSE(scenario_holds(*find_scenario_param("activation.start_min"), stepped));
    EXPECT_TRUE(scenario_holds(*find_scenario_param("activation.start_step_min"), stepped));
    EXPECT_FALSE(scenario_holds(*find_scenario_param("activation.horizon_min"), plain));
    EXPECT_FALSE(scenario_holds(*find_scenario_param("activation.horizon_min"), dispatches));
    EXPECT_FALSE(scenario_holds(*find_scenario_param("dispatch.horizon_min"), events));
    EXPECT_FALSE(scenario_holds(*find_scenario_param("dispatch.start_min"), dispatches));
    EXPECT_TRUE(scenario_holds(*find_scenario_param("dispatch.start_step_min"), dispatches));
    EXPECT_TRUE(scenario_holds(*find_scenario_param("dispatch.start_min"), dispatches_listed));
    EXPECT_FALSE(
        scenario_holds(*find_scenario_param("dispatch.start_step_min"), dispatches_listed));
    EXPECT_TRUE(scenario_holds(*find_scenario_param("run.heaters"), plain));
}

// Every data file is keyed by the checksum of its content, and each checksum role names
// the data key it belongs to.
TEST(ScenarioParams, EveryDataFileHasAChecksumRole) {
    const Inputs& in = test::paper_inputs();
    for (const ScenarioParam& p : scenario_params()) {
        if (!std::holds_alternative<Field<std::filesystem::path>>(p.member)) continue;
        const auto it = std::find_if(in.checksums.begin(), in.checksums.end(),
                                     [&](const auto& c) { return c.role == p.key; });
        ASSERT_NE(it, in.checksums.end()) << p.name();
        Inputs changed = in;
        for (auto& c : changed.checksums)
            if (c.role == p.key) c.sha256 = "0000";
        const Scenario& s = test::paper_scenario();
        EXPECT_EQ(simulation_key(s, changed) != simulation_key(s, in), p.simulation) << p.name();
        EXPECT_NE(parameters_key(s, changed, false), parameters_key(s, in, false)) << p.name();
    }
}

// The flag `simulation` is what the simulation does: nudging a parameter that it marks as
// not changing the simulation leaves everything the simulation delivers as it was, so a cache
// hit is right: every type's tallies, the replicas' spread of each area's profiles and the
// events (the base scenario requests some, so that the activation keys are tried too).
// Nudging one that it marks changes the key; whether a small nudge also moves the tallies
// depends on the case (a room cap that February never reaches, a share that no household of
// 256 crosses), so that direction is not asserted here.
TEST(ScenarioParams, SimulationFlagMatchesTheTallies) {
    TempDir dir;
    Scenario base = test::with_events(test::small_paper_scenario(256, 100, {2}), 1020, 60, 120);
    base.run().areas = {"Sicily"};
    base.run().warmup_days = 0;
    base.run().replicas = 2;
    base.activation().activation_ramp_min = 10;
    base.activation().activation_release_min = 10;
    const Inputs in = load_inputs(base);
    const auto& kernel = kernels::select_kernel("");
    const ModelRun ref = run_model(base, in, kernel);
    const auto tallies_of = [](const ModelRun& r) {
        std::map<std::uint32_t, ConditionTallies> by_type;
        for (std::size_t t = 0; t < r.types.size(); ++t) {
            ConditionTallies one(1, r.tallies.months());
            one.set_type(0, r.tallies, t);
            by_type[r.types[t].type_id] = one;
        }
        return by_type;
    };
    const auto ref_tallies = tallies_of(ref);
    // The same simulated quantities where both runs have them (a nudge may add areas, months
    // or events; what it keeps must be equal). Areas are matched by name.
    const auto same_simulation = [&](const Scenario& s, const ModelRun& r) {
        for (const auto& [type, tallies] : tallies_of(r)) {
            const auto it = ref_tallies.find(type);
            if (it == ref_tallies.end()) continue;  // a type only the nudged areas hold
            for (std::size_t mi = 0; mi < std::min(tallies.months(), it->second.months()); ++mi)
                for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc)
                    if (tallies(0, mi, oc).on != it->second(0, mi, oc).on ||
                        tallies(0, mi, oc).episodes != it->second(0, mi, oc).episodes)
                        return false;
        }
        for (const AreaMonth& am : r.area_months)
            for (const AreaMonth& was : ref.area_months)
                if (s.run().areas[am.area] == base.run().areas[was.area] && am.month == was.month &&
                    (am.profile_mw != was.profile_mw || am.profile_se_mw != was.profile_se_mw))
                    return false;
        for (const EventResult& e : r.events)
            for (const EventResult& was : ref.events)
                if (s.run().areas[e.area] == base.run().areas[was.area] && e.month == was.month &&
                    e.spec.direction == was.spec.direction &&
                    e.spec.start_min == was.spec.start_min &&
                    e.spec.window_min == was.spec.window_min &&
                    e.spec.horizon_min == was.spec.horizon_min &&
                    (e.event_mw != was.event_mw || e.base_mw != was.base_mw))
                    return false;
        return true;
    };
    for (const ScenarioParam& p : scenario_params()) {
        if (std::holds_alternative<Field<std::filesystem::path>>(p.member)) continue;
        SCOPED_TRACE(p.name());
        const Scenario s = test::nudged(p, base, test::products_scenario(), dir.path());
        ASSERT_NO_THROW(validate_scenario(s));
        EXPECT_EQ(simulation_key(s, in) != simulation_key(base, in), p.simulation);
        EXPECT_NE(parameters_key(s, in, false), parameters_key(base, in, false));
        if (!p.simulation) {
            EXPECT_TRUE(same_simulation(s, run_model(s, in, kernel)))
                << "marked as not changing the simulation, but it does";
        }
    }
}

// A sweep axis may be any parameter, and the sweep's definition changes with each.
TEST(ScenarioParams, EveryParameterIsASweepAxis) {
    TempDir dir;
    const std::string base = default_scenario_path().string();
    for (const ScenarioParam& p : scenario_params()) {
        if (std::holds_alternative<Field<std::filesystem::path>>(p.member)) continue;
        // A list that is empty by default (dispatch.products) sweeps over two non-empty ones.
        const Scenario& products = test::products_scenario();
        const Scenario& paper =
            param_value_json(p, test::paper_scenario()) == "[]" ? products : test::paper_scenario();
        const Scenario alt = test::nudged(p, paper, products, dir.path());
        const auto file =
            dir.write("sweep.toml",
                      fmt::format("scenario = \"{}\"\n[axes]\n\"{}\" = [{}, {}]\n", base, p.name(),
                                  param_value_json(p, paper), param_value_json(p, alt)));
        SCOPED_TRACE(p.name());
        Sweep sweep;
        ASSERT_NO_THROW(sweep = load_sweep(file, {}));
        ASSERT_EQ(sweep.size(), 2u);
        EXPECT_EQ(param_value_json(p, sweep.build(0).scenario), param_value_json(p, paper));
        EXPECT_EQ(param_value_json(p, sweep.build(1).scenario), param_value_json(p, alt));
        EXPECT_NE(parameters_key(sweep.build(0).scenario, *sweep.build(0).inputs, false),
                  parameters_key(sweep.build(1).scenario, *sweep.build(1).inputs, false));
    }
}

}  // namespace
}  // namespace ewhflex
