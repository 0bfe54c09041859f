// Overrides (engine/scenario/scenario_override.hpp): a command-line text becomes the TOML value of
// its key's type, and an overridden key's errors and later checks name the override's place.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "run_table.hpp"
#include "scenario.hpp"
#include "scenario_override.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

// A value's type and content: "2" (whole number), "0.4." (number), "'a'" (string), "[2 8]".
std::string described(const toml::node& n) {
    if (const toml::array* a = n.as_array()) {
        std::vector<std::string> items;
        for (const toml::node& e : *a) items.push_back(described(e));
        return fmt::format("[{}]", fmt::join(items, " "));
    }
    if (n.is_integer()) return std::to_string(*n.value<std::int64_t>());
    if (n.is_floating_point()) return fmt::format("{}.", *n.value<double>());
    return fmt::format("'{}'", *n.value<std::string>());
}

std::string from_text(const char* key, const std::string& text) {
    return described(*override_from_text(*find_scenario_param(key), text, "--option"));
}

TEST(ScenarioOverride, CommandLineTextBecomesTheKeysType) {
    EXPECT_EQ(from_text("run.heaters", "128"), "128");
    EXPECT_EQ(from_text("run.heaters", "12.5"), "12.5.");      // refused by the reader's type check
    EXPECT_EQ(from_text("run.heaters", "abc"), "'abc'");       // likewise
    EXPECT_EQ(from_text("room.cooled_share", "0.4"), "0.4.");  // a number key
    EXPECT_EQ(from_text("run.months", "2,,8"), "[2 8]");       // empty items dropped
    EXPECT_EQ(from_text("run.months", ","), "[]");
    EXPECT_EQ(from_text("run.areas", "Sicily,12"), "['Sicily' '12']");  // names stay names
    test::expect_input_error([] { from_text("run.seed", "99999999999999999999"); },
                             {"--option:", "'99999999999999999999'", "at most 64 bits"});
}

TEST(ScenarioOverride, AnOverriddenKeyIsNamedAtItsPlaceAndALaterOneWins) {
    const std::filesystem::path paper = default_scenario_path();
    const auto heaters = [](long n, const char* where) {
        return ScenarioOverride{
            "run", "heaters", std::make_shared<toml::value<std::int64_t>>(n), {where, 0}};
    };
    test::expect_input_error(
        [&] {
            scenario_with_overrides(parse_scenario_file(paper), paper, {heaters(0, "--heaters")});
        },
        {"--heaters: run.heaters = 0 is out of range, expected 1 to 100000000"});
    const Scenario s = scenario_with_overrides(parse_scenario_file(paper), paper,
                                               {heaters(0, "first"), heaters(64, "second")});
    EXPECT_EQ(s.run().heaters, 64);
    EXPECT_EQ(s.source_of("run.heaters").where, "second");
}

}  // namespace
}  // namespace ewhflex
