// Limits exactly at the limit (docs/robustness.md): the TOML nesting bound, the quoted excerpt
// of a value, the input size, the sweep's case count, each accepted at its limit and refused
// one past it; and the memory estimate's parts, each at least the bytes of the structures it
// stands for (sizeof times counts), so that a part dropped or a factor lost shows.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "activation.hpp"
#include "activation_table.hpp"
#include "battery_tally.hpp"
#include "condition_kinds.hpp"
#include "data_location.hpp"
#include "demand_table.hpp"
#include "dispatch_table.hpp"
#include "file_access.hpp"
#include "heater_block.hpp"
#include "input_error.hpp"
#include "memory_estimate.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "simulation.hpp"
#include "sweep.hpp"
#include "test_support.hpp"
#include "toml_nesting.hpp"

namespace ewhflex {
namespace {

static_assert(MAX_TOML_NESTING == 32, "the texts below are built for a bound of 32 levels");

std::string repeat(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

void accepted(const std::string& text) {
    EXPECT_NO_THROW(check_toml_nesting(text, "x.toml")) << text.substr(0, 80);
}
void refused(const std::string& text, const std::string& where) {
    test::expect_input_error([&] { check_toml_nesting(text, "x.toml"); },
                             {where, "nest deeper than 32 levels"});
}

// Every way of nesting, at 32 levels and at 33; the message points at the character that
// makes the 33rd level.
TEST(Limits, TomlNestingOfThirtyTwoLevelsIsAcceptedAndThirtyThreeRefused) {
    // A dotted key of k parts is k levels: the 32nd dot makes the 33rd (column 64).
    accepted(repeat("a.", 31) + "a = 1\n");
    refused(repeat("a.", 32) + "a = 1\n", "x.toml:1:64:");
    // Under a header of one part: 1 + k.
    accepted("[run]\n" + repeat("a.", 30) + "a = 1\n");
    refused("[run]\n" + repeat("a.", 31) + "a = 1\n", "x.toml:2:62:");
    // A header of k parts.
    accepted("[" + repeat("t.", 31) + "t]\n");
    refused("[" + repeat("t.", 32) + "t]\n", "x.toml:1:65:");
    // n nested arrays under a key: 1 + n.
    accepted("a = " + repeat("[", 31) + "1" + repeat("]", 31) + "\n");
    refused("a = " + repeat("[", 32) + "1" + repeat("]", 32) + "\n", "x.toml:1:36:");
    // n inline tables: each is its key and its table, 2n levels; the dotted key inside the
    // 15th adds its parts: 30 + 2 = 32.
    const std::string tables = "a = " + repeat("{b = ", 14) + "{";
    accepted(tables + "x.y = 1" + repeat("}", 15) + "\n");
    refused(tables + "x.y.z = 1" + repeat("}", 15) + "\n", "x.toml:1:79:");
    // toml++ itself parses a file at the bound: what stops such a scenario is its content.
    test::TempDir dir;
    const auto file = dir.write("deep.toml", "[run]\n" + repeat("a.", 30) + "a = 1\n");
    const std::string message = test::expect_input_error([&] { load_scenario(file); }, {});
    EXPECT_EQ(message.find("deeper"), std::string::npos) << message;
}

// A value of 200 bytes is quoted whole; one of 201 is cut to 200 and says its size.
TEST(Limits, AQuotedValueOfTwoHundredBytesIsWholeAndOfTwoHundredAndOneCut) {
    static_assert(MAX_QUOTED_BYTES == 200);
    const std::string at(200, 'v'), past(201, 'v');
    EXPECT_EQ(quote_value(at), "'" + at + "'");
    EXPECT_EQ(quote_value(past), "'" + at + "... (201 bytes in all)'");
}

// A file of exactly 1 GiB may be read; one byte more is refused before it is read (sparse
// files: nothing is written).
TEST(Limits, AnInputOfOneGibibyteIsAcceptedAndOneByteMoreRefused) {
    static_assert(MAX_INPUT_BYTES == std::uintmax_t(1) << 30);
    test::TempDir dir;
    const auto sized = [&](const char* name, std::uintmax_t bytes) {
        const auto p = dir.path() / name;
        const int fd = ::open(p.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
        EXPECT_GE(fd, 0);
        EXPECT_EQ(::ftruncate(fd, off_t(bytes)), 0);
        ::close(fd);
        return p;
    };
    EXPECT_EQ(regular_file_problem(sized("at.csv", MAX_INPUT_BYTES)), std::nullopt);
    const auto problem = regular_file_problem(sized("past.csv", MAX_INPUT_BYTES + 1));
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("1073741825 bytes, more than the 1024 MiB"), std::string::npos)
        << *problem;
}

// Axes of exactly MAX_SWEEP_CASES cases are counted; one more case is refused, in the
// count and in a sweep file (refused before any case is expanded).
TEST(Limits, TenThousandSweepCasesAreCountedAndOneMoreRefused) {
    static_assert(MAX_SWEEP_CASES == 10000);
    EXPECT_EQ(count_cases({100, 100}, "s.toml"), 10000u);
    EXPECT_EQ(count_cases({2500, 4, 1}, "s.toml"), 10000u);
    EXPECT_EQ(count_cases({10000}, "s.toml"), 10000u);
    test::expect_input_error([] { count_cases({10001}, "s.toml"); },
                             {"s.toml: the axes make 10001 cases, more than the limit of 10000"});
    test::expect_input_error(
        [] {
            count_cases({2500, 4, 2}, "s.toml");
        },
        {"the axes make 2500 x 4 x 2 cases"});
    test::TempDir dir;
    std::string text = "scenario = \"" + data_dir().path.string() +
                       "/scenarios/paper.toml\"\n[axes]\n\"run.seed\" = [";
    for (int i = 0; i < 2001; ++i) text += (i ? ", " : "") + std::to_string(i + 1);
    text += "]\n\"room.cooled_share\" = [0.1, 0.2, 0.3, 0.4, 0.5]\n";
    test::expect_input_error([&] { load_sweep(dir.write("sweep.toml", text), {}); },
                             {"sweep.toml", "cases, more than the limit of 10000"});
}

// The counts the memory estimate is made of.
struct Counts {
    double replicas, months, types, areas;
    explicit Counts(const Scenario& s, const Inputs& in)
        : replicas(replicas_used(s.run())),
          months(double(s.run().months.size())),
          types(double(in.zones.size() * in.classes.size())),
          areas(double(s.run().areas.size())) {}
    // One type's tallies: each operating condition of each month and the battery's counts of
    // each month's base (docs/model.md §22), full sample and replicas.
    double type_tallies() const {
        return (replicas + 1) * months *
               (OPERATING_CONDITIONS * sizeof(ConditionTally) + sizeof(BatteryTally));
    }
    // One area's profiles: 1440 doubles per month and condition, full sample and replicas.
    double area_profiles() const {
        return (replicas + 1) * months * OPERATING_CONDITIONS * 1440 * sizeof(double);
    }
};

double run_bytes(const Scenario& s, const Inputs& in, int threads) {
    return double(estimated_run_bytes(s, in, threads));
}

Scenario estimated() {
    Scenario s = test::small_paper_scenario(100000, 200, {2, 8});
    s.run().replicas = 20;
    return s;
}

// Each area, type, replica and thread added to a run adds at least the bytes of what it
// brings: an area its profiles, a type its tallies, a replica a tally per type and a profile
// per area, a thread a worker's block (households, a state per condition, the flow rows of a
// day and the longest draw past midnight) and its own replica tallies.
TEST(Limits, EachPartOfTheRunEstimateIsAtLeastWhatItStandsFor) {
    const Inputs& in = test::paper_inputs();
    const Scenario s = estimated();
    const Counts c(s, in);
    ASSERT_GE(c.replicas, 20);
    Scenario more_areas = s;
    more_areas.run().areas.push_back(
        s.run().areas.front());  // the estimate counts areas, not names
    EXPECT_GE(run_bytes(more_areas, in, 2) - run_bytes(s, in, 2), c.area_profiles());

    Inputs fewer_classes = in;
    fewer_classes.classes.pop_back();
    EXPECT_GE(run_bytes(s, in, 2) - run_bytes(s, fewer_classes, 2),
              double(in.zones.size()) * c.type_tallies());

    Scenario more_replicas = s;
    more_replicas.run().replicas += 1;
    EXPECT_GE(run_bytes(more_replicas, in, 2) - run_bytes(s, in, 2),
              c.types * c.months *
                      (OPERATING_CONDITIONS * sizeof(ConditionTally) + sizeof(BatteryTally)) +
                  c.areas * c.months * OPERATING_CONDITIONS * 1440 * sizeof(double));

    const double worker = sizeof(kernels::HouseholdBlock) +
                          c.months * OPERATING_CONDITIONS * sizeof(kernels::ThermalBlock) +
                          (1440.0 + s.demand().draw_max_duration_min) * kernels::BLOCK_HEATERS * 4 +
                          c.type_tallies();
    EXPECT_GE(run_bytes(s, in, 3) - run_bytes(s, in, 2), worker);
    // The whole: every type's tallies and every area's profiles at least.
    EXPECT_GE(run_bytes(s, in, 1), c.types * c.type_tallies() + c.areas * c.area_profiles());
}

// Dispatches count, beside their fleets, the draws a pass lays out minute by minute over its
// controlled minutes (a 32-bit start per block and minute): the longest window's, and with a
// rebound cap its horizon too, which the controller steps as well.
TEST(Limits, TheDispatchPartCountsThePassDrawsOfItsLongestControlledMinutes) {
    const Inputs& in = test::paper_inputs();
    Scenario hour = estimated();
    hour.dispatch().present = true;
    hour.dispatch().dispatch_windows_min = {15, 60};
    hour.dispatch().dispatch_horizon_min = 360;
    Scenario day = hour;
    day.dispatch().dispatch_windows_min = {15, 1440};
    Scenario capped = hour;
    capped.dispatch().dispatch_rebound_cap = 0.5;
    const Counts c(hour, in);
    const double blocks = c.types * double(hour.run().heaters) / kernels::BLOCK_HEATERS;
    EXPECT_GE(run_bytes(day, in, 2) - run_bytes(hour, in, 2), blocks * 1380 * 4);
    EXPECT_GE(run_bytes(capped, in, 2) - run_bytes(hour, in, 2), blocks * 360 * 4);
}

// Events add at least the area sums (full sample base and event, and a deviation per
// replica, in double per event minute) and one type's event tallies (two int64 per event
// minute per replica); a sweep's cache keeps every type's event tallies beside its condition
// tallies.
TEST(Limits, TheEventPartsOfTheEstimateAreAtLeastTheirTallies) {
    const Inputs& in = test::paper_inputs();
    const Scenario plain = estimated();
    Scenario events = test::with_events(plain, 1020, 240, 600);
    events.activation().activation_start_min = {60, 1020};
    const Counts c(events, in);
    double minutes = 0;  // summed over the scenario's events, per month
    for (const EventSpec& e : scenario_events(events.activation())) minutes += e.length_min();
    ASSERT_EQ(minutes, 4 * 840.0);
    const double area_sums = c.areas * c.months * (c.replicas + 2) * minutes * sizeof(double);
    const double type_events = c.replicas * c.months * minutes * 2 * sizeof(std::int64_t);
    for (int threads : {1, 2})
        EXPECT_GE(run_bytes(events, in, threads) - run_bytes(plain, in, threads),
                  area_sums + type_events)
            << threads << " threads";
    EXPECT_GE(double(estimated_cached_bytes(events, in)),
              c.types * (c.type_tallies() + type_events));
    EXPECT_GE(
        double(estimated_cached_bytes(events, in)) - double(estimated_cached_bytes(plain, in)),
        c.types * type_events);
}

}  // namespace
}  // namespace ewhflex
