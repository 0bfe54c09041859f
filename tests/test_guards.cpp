// Issue 20's guards, each at the case a mutant of the third hardening round slipped past
// (docs/testing.md, "Hardening, third round"): the process limits counted from what is
// already mapped and the tightest limit at any level, the output guard's every name and
// input, the unknown-area hint at its bound, a repeated area however it is given.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <optional>
#include <tuple>

#include "data_table.hpp"
#include "inputs.hpp"
#include "memory_estimate.hpp"
#include "output_guard.hpp"
#include "run_files.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "scenario_override.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

// The bytes of field `field` of /proc/self/statm (0: the address space, 5: data and stack).
std::uint64_t mapped_bytes(int field) {
    std::ifstream statm("/proc/self/statm");
    std::uint64_t pages = 0;
    for (int i = 0; i <= field; ++i) statm >> pages;
    return pages * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

// ulimit -v and ulimit -d bind when tightest, as the room left above what the process has
// already mapped; the soft limit is lowered for the call only (and restored: soft <= hard).
TEST(Guards, AProcessLimitIsTheRoomAboveWhatIsMapped) {
    constexpr std::uint64_t ROOM = 256ull << 20;
    const auto before = memory_limit();
    if (!before || before->bytes < 4 * ROOM) GTEST_SKIP() << "another limit is tighter";
    for (const auto& [resource, field, name] :
         {std::tuple{RLIMIT_AS, 0, "RLIMIT_AS (ulimit -v)"},
          std::tuple{RLIMIT_DATA, 5, "RLIMIT_DATA (ulimit -d)"}}) {
        struct rlimit old {};
        ASSERT_EQ(::getrlimit(resource, &old), 0);
        const std::uint64_t used = mapped_bytes(field);
        if (old.rlim_max != RLIM_INFINITY && old.rlim_max < used + ROOM)
            GTEST_SKIP() << name << ": the hard limit leaves less room than the test needs";
        std::optional<MemoryLimit> limit;
        {
            // Restored however the call ends: the rest of the suite runs without the limit.
            const struct Restore {
                int resource;
                struct rlimit old;
                ~Restore() { ::setrlimit(resource, &old); }
            } restore{resource, old};
            struct rlimit tight = old;
            tight.rlim_cur = used + ROOM;
            ASSERT_EQ(::setrlimit(resource, &tight), 0);
            limit = memory_limit();
        }
        ASSERT_TRUE(limit.has_value());
        EXPECT_EQ(limit->name, name);
        EXPECT_LE(limit->bytes, ROOM) << name;  // what is mapped is not room
        EXPECT_GT(limit->bytes, ROOM / 2) << name;
    }
}

// The tightest cgroup binds wherever it is: here the process's own, below a looser parent.
TEST(Guards, TheTightestCgroupOfTheHierarchyBinds) {
    test::TempDir dir;
    const auto put = [&](const std::string& path, const std::string& text) {
        std::filesystem::create_directories((dir.path() / path).parent_path());
        std::ofstream(dir.path() / path) << text;
    };
    put("proc", "0::/jobs/two\n");
    put("sys/jobs/two/memory.max", "300\n");
    put("sys/jobs/two/memory.current", "100\n");
    put("sys/jobs/memory.max", "1000\n");
    put("sys/jobs/memory.current", "400\n");
    const auto room = cgroup_memory_room(dir.path() / "proc", dir.path() / "sys");
    ASSERT_TRUE(room.has_value());
    EXPECT_EQ(room->bytes, 200u);
    EXPECT_NE(room->name.find("memory.max of /jobs/two"), std::string::npos) << room->name;
}

// Every name a run writes is guarded (its own manifest.json too), a FIFO where an output goes
// is refused before anything is written, and the scenario file is one of the run's inputs.
TEST(Guards, TheManifestAFifoAndTheScenarioFileAreGuarded) {
    test::TempDir dir;
    const auto out = dir.path() / "out";
    std::filesystem::create_directories(out);
    ASSERT_EQ(::mkfifo((out / "energy.csv").c_str(), 0644), 0);
    test::expect_input_error([&] { refuse_outputs_that_cannot_be_replaced(run_output_paths(out)); },
                             {"energy.csv", "is not a regular file", "nothing was written"});

    const auto manifest = dir.write("manifest.json", "{}\n");
    test::expect_input_error(
        [&] { refuse_outputs_that_are_inputs(run_output_paths(dir.path()), {manifest}); },
        {"manifest.json", "is an input of this run"});

    Scenario s = test::paper_scenario();
    s.file = dir.path() / "run.json";  // a scenario named as an output of its --out
    const Inputs& in = test::paper_inputs();
    const std::vector<std::filesystem::path> inputs = run_input_paths(s, in);
    ASSERT_EQ(inputs.size(), in.checksums.size() + 1);
    EXPECT_EQ(inputs.front(), s.file);
}

// Up to five areas the hint lists them all; from six on, the five closest and the count.
TEST(Guards, TheUnknownAreaHintListsAllFiveOrTheClosestFiveOfSix) {
    test::TempDir dir;
    std::string table = "area,installed_mw,B,C,D,E,F\nSicily,934.76,85,6,5,3,0\n";
    for (int i = 2; i <= 5; ++i) table += "Area" + std::to_string(i) + ",100,85,6,5,3,0\n";
    Scenario s = test::paper_scenario();
    s.run().areas = {"Sicliy"};
    s.data().areas_csv = dir.write("five.csv", table);
    const std::string all = "'Sicily', 'Area2', 'Area3', 'Area4', 'Area5'";
    const std::string five = test::expect_input_error(
        [&] { load_inputs(s); }, {"did you mean 'Sicily'", "(it has " + all + ")"});
    EXPECT_EQ(five.find("closest"), std::string::npos) << five;
    s.data().areas_csv = dir.write("six.csv", table + "Area6,100,85,6,5,3,0\n");
    const std::string six = test::expect_input_error(
        [&] { load_inputs(s); }, {"(it has 6 areas; the closest: " + all + ")"});
    EXPECT_EQ(six.find("Area6"), std::string::npos) << six;
}

// A repeated area is refused however the list was given (--areas, a sweep axis, Python: all
// overrides read by the reader), right after itself as well as further on.
TEST(Guards, AnAreaRepeatedRightAfterItselfIsRefused) {
    const std::filesystem::path paper = default_scenario_path();
    const ScenarioParam& areas = *find_scenario_param("run.areas");
    for (const auto& [text, twice] :
         {std::pair<std::string, std::string>{"Sicily,Sicily", "Sicily"},
          {"Italy,Sicily,Italy", "Italy"}})
        test::expect_input_error(
            [&] {
                scenario_with_overrides(
                    parse_scenario_file(paper), paper,
                    {{"run", "areas", override_from_text(areas, text, "--areas"), {"--areas", 0}}});
            },
            {"--areas: run.areas lists '" + twice + "' twice"});
}

}  // namespace
}  // namespace ewhflex
