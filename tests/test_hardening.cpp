// The hardening of inputs and outputs (docs/robustness.md): bounded and escaped quotes in
// messages, the TOML nesting bound, what "cannot read" means, output-folder locking,
// staging, manifests and leftovers, outputs that are inputs, sweep fingerprints, labels,
// case limits, the data folder named by the environment and the memory estimate.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "activation_table.hpp"
#include "csv_table.hpp"
#include "data_location.hpp"
#include "file_access.hpp"
#include "memory_estimate.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "output_guard.hpp"
#include "run_errors.hpp"
#include "run_files.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "suggest.hpp"
#include "sweep.hpp"
#include "test_support.hpp"
#include "toml_nesting.hpp"

namespace ewhflex {
namespace {

TEST(Messages, QuoteABoundedEscapedExcerpt) {
    EXPECT_EQ(quote_value("eighty"), "'eighty'");
    EXPECT_EQ(quote_value("a\nb\x01"), "'a\\x0Ab\\x01'");
    EXPECT_EQ(quote_value("O'Brien"), "'O\\x27Brien'");
    EXPECT_EQ(quote_value("\xff"), "'\\xFF'");  // not UTF-8
    EXPECT_EQ(quote_value("°C"), "'°C'");       // UTF-8 stays
    const std::string huge(10 << 20, 'x');
    const std::string q = quote_value(huge);
    EXPECT_LT(q.size(), 2 * MAX_QUOTED_BYTES);
    EXPECT_NE(q.find("10485760 bytes"), std::string::npos);
    EXPECT_EQ(InputError("f\x1b.csv", 3, 0, "m").what(), std::string("f\\x1B.csv:3: m"));
}

TEST(TomlNesting, RefusesDeepKeysArraysAndTablesAndIgnoresStringsAndComments) {
    std::string dotted = "[run]\n";
    for (int i = 0; i < 100000; ++i) dotted += "a.";
    dotted += "a = 1\n";
    test::expect_input_error([&] { check_toml_nesting(dotted, "x.toml"); },
                             {"x.toml:2:", "nest deeper than 32"});
    test::expect_input_error(
        [&] { check_toml_nesting("a = " + std::string(40, '[') + std::string(40, ']'), "x.toml"); },
        {"x.toml:1:", "deeper"});
    std::string inline_tables = "a = ";
    for (int i = 0; i < 40; ++i) inline_tables += "{b = ";
    test::expect_input_error([&] { check_toml_nesting(inline_tables, "x.toml"); }, {"x.toml:1:"});
    std::string header = "[";
    for (int i = 0; i < 40; ++i) header += "t.";
    test::expect_input_error([&] { check_toml_nesting(header + "t]\n", "x.toml"); }, {"x.toml:1:"});
    // Brackets and dots in strings and comments are not nesting.
    check_toml_nesting("a = \"" + std::string(100, '[') + "\" # " + std::string(100, '{') +
                           "\nb = '''" + std::string(100, '.') + "'''\nc = 1.5\n",
                       "x.toml");
    check_toml_nesting(read_file(default_scenario_path()), "paper.toml");
    // Closed arrays and inline tables under dotted keys add no depth to what follows, and a
    // backslash escapes nothing in a literal string (the second string is all brackets).
    std::string flat;
    for (int i = 0; i < 100; ++i) (flat += 'k') += std::to_string(i) + ".x = [{a.b = [1]}]\n";
    check_toml_nesting(flat, "x.toml");
    check_toml_nesting("a = ['C:\\', '" + std::string(100, '[') + "']\n", "x.toml");
    test::expect_input_error([&] { load_scenario(test::TempDir().write("deep.toml", dotted)); },
                             {"deep.toml:2:", "deeper"});
}

TEST(FileAccess, SaysWhatIsWrongInsteadOfNotFound) {
    test::TempDir dir;
    const auto p = dir.path();
    EXPECT_EQ(regular_file_problem(p / "missing.csv"), "not found");
    ASSERT_EQ(::mkfifo((p / "fifo.csv").c_str(), 0644), 0);
    EXPECT_NE(regular_file_problem(p / "fifo.csv")->find("FIFO"), std::string::npos);
    EXPECT_NE(regular_file_problem(p)->find("folder"), std::string::npos);
    std::filesystem::create_symlink(p / "nowhere", p / "dangling.csv");
    EXPECT_NE(regular_file_problem(p / "dangling.csv")->find("target does not exist"),
              std::string::npos);
    std::filesystem::create_symlink(p / "loop_b", p / "loop_a");
    std::filesystem::create_symlink(p / "loop_a", p / "loop_b");
    EXPECT_NE(regular_file_problem(p / "loop_a")->find("loop"), std::string::npos);
    EXPECT_NE(regular_file_problem(p / std::string(5000, 'x'))->find("too long"),
              std::string::npos);
    EXPECT_NE(regular_file_problem(p / "a\xff.csv")->find("UTF-8"), std::string::npos);
    test::expect_input_error([&] { read_file(p / "fifo.csv"); }, {"fifo.csv", "FIFO"});
    EXPECT_EQ(read_file(dir.write("ok.csv", "a,b\n")), "a,b\n");
}

TEST(OutputDir, LocksCommitsWithAManifestAndCleansLeftoversOfDeadRuns) {
    test::TempDir dir;
    const auto out = dir.path() / "out";
    // A PID that is certainly dead: a child that has exited and been reaped.
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    std::filesystem::create_directories(out / (".ewhflex-staging-" + std::to_string(child)));
    std::ofstream(out / (".profiles.csv.tmp-" + std::to_string(child))) << "old";
    std::ofstream(out / "notes.txt") << "mine";
    // The staging folder of a live run (the process that started this test) stays.
    const std::string live = ".ewhflex-staging-" + std::to_string(::getppid());
    std::filesystem::create_directories(out / live);
    {
        OutputDir first(out);
        test::expect_input_error(
            [&] { OutputDir second(out); },
            {"in use by another ewhflex process", "PID " + std::to_string(::getpid())});
        first.stage("a.csv", "x\n0\n");
        first.commit("fp");
        first.stage("a.csv", "x\n1\n");  // replaced: the manifest lists the new bytes only
        EXPECT_EQ(read_file(out / "a.csv"), "x\n0\n");  // staged, not yet in place
        first.commit("fp");
    }
    EXPECT_EQ(OutputDir::incomplete(out, "fp"), std::nullopt);
    EXPECT_NE(OutputDir::incomplete(out, "other"), std::nullopt);
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(out))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{live, "a.csv", "manifest.json", "notes.txt"}));
    std::ofstream(out / "a.csv") << "changed";
    EXPECT_NE(OutputDir::incomplete(out)->find("does not match"), std::string::npos);
    std::filesystem::remove(out / MANIFEST_FILE);
    EXPECT_NE(OutputDir::incomplete(out), std::nullopt);

    // A run that fails before committing leaves no folder it created.
    { OutputDir never(dir.path() / "new" / "deeper"); }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "new"));
}

TEST(OutputGuard, RefusesOutputsThatAreInputsByNameHardLinkOrSymlink) {
    test::TempDir dir;
    const auto input = dir.write("profiles.csv", "hour,share_percent\n");
    test::expect_input_error(
        [&] { refuse_outputs_that_are_inputs(run_output_paths(dir.path()), {input}); },
        {"profiles.csv", "is an input of this run"});
    const auto other = dir.path() / "other";
    std::filesystem::create_directories(other);
    std::filesystem::create_hard_link(input, other / "energy.csv");
    test::expect_input_error(
        [&] { refuse_outputs_that_are_inputs(run_output_paths(other), {input}); }, {"energy.csv"});
    const auto third = dir.path() / "third";
    std::filesystem::create_directories(third);
    std::filesystem::create_symlink(input, third / "run.json");
    test::expect_input_error(
        [&] { refuse_outputs_that_are_inputs(run_output_paths(third), {input}); }, {"run.json"});
    refuse_outputs_that_are_inputs(run_output_paths(dir.path() / "empty"), {input});
}

// The one writer of a run's files (CLI, sweep cases, Python's Result.write): it refuses a
// folder holding an input before writing anything, and lists exactly what it wrote.
TEST(OutputGuard, TheRunWriterRefusesAnInputAndListsWhatItWrote) {
    test::TempDir dir;
    const auto input = dir.write("profiles.csv", "hour,share_percent\n");
    const std::vector<RunFile> files{{"profiles.csv", "area\n"}, {"run.json", "{}\n"}};
    {
        OutputDir out(dir.path());
        test::expect_input_error([&] { write_run_files(out, files, {input}, "fp"); },
                                 {"profiles.csv", "is an input of this run"});
    }
    EXPECT_EQ(read_file(input), "hour,share_percent\n");
    EXPECT_FALSE(std::filesystem::exists(dir.path() / MANIFEST_FILE));
    const auto other = dir.path() / "other";
    OutputDir out(other);
    EXPECT_EQ(write_run_files(out, files, {input}, "fp"),
              (std::vector<std::string>{"profiles.csv", "run.json", MANIFEST_FILE}));
    EXPECT_EQ(OutputDir::incomplete(other, "fp"), std::nullopt);
    EXPECT_EQ(read_file(other / "profiles.csv"), "area\n");
}

std::filesystem::path write_sweep(const test::TempDir& dir, const std::string& body) {
    const std::string data = data_dir().path.string();
    return dir.write("sweep.toml", "scenario = \"" + data +
                                       "/scenarios/paper.toml\"\n[set]\n"
                                       "\"run.heaters\" = 64\n\"run.t0min_profiles\" = 200\n" +
                                       body);
}

TEST(SweepHardening, FingerprintCoversEveryInputByteAndLabelsShowWhatRan) {
    test::TempDir dir;
    const std::string data = data_dir().path.string();
    std::filesystem::copy(data + "/areas.csv", dir.path() / "areas.csv");
    const auto sweep_file =
        write_sweep(dir,
                    "\"data.areas\" = \"areas.csv\"\n[axes]\n\"run.seed\" = [1, 2]\n"
                    "\"room.cooled_share\" = [0.1, 0.30000000000000004]\n");
    const Sweep before = load_sweep(sweep_file, {});
    EXPECT_EQ(before.build(2).values[0],
              "0.30000000000000004");  // axes in key order  // shortest round trip
    std::string areas = read_file(dir.path() / "areas.csv");
    areas.replace(areas.find("934.76"), 6, "934.77");  // installed_mw of Sicily
    std::ofstream(dir.path() / "areas.csv", std::ios::trunc) << areas;
    const Sweep after = load_sweep(sweep_file, {});
    EXPECT_NE(before.definition_sha256, after.definition_sha256);
    EXPECT_NE(before.build(0).fingerprint, after.build(0).fingerprint);
    EXPECT_NE(std::find(before.inputs.begin(), before.inputs.end(),
                        (dir.path() / "areas.csv").lexically_normal()),
              before.inputs.end());

    const Sweep overridden = load_sweep(
        sweep_file, {{"run", "seed", std::make_shared<toml::value<std::int64_t>>(5), {"test", 0}}});
    EXPECT_EQ(overridden.build(0).values[1], "5");  // the seed that ran, not the axis's 1
    EXPECT_NE(overridden.build(0).fingerprint, before.build(0).fingerprint);
}

TEST(SweepHardening, CountsCasesWithoutOverflowAndNamesTheSweepLine) {
    test::TempDir dir;
    std::string axes = "[axes]\n";
    const char* keys[] = {"run.seed",          "run.warmup_days",    "run.measured_days",
                          "room.cooled_share", "thermal.deadband_c", "demand.daily_volume_l",
                          "run.replicas",      "run.heaters"};
    for (const char* k : keys) {  // 256^8 = 2^64 cases
        axes += std::string("\"") + k + "\" = [";
        for (int i = 0; i < 256; ++i) axes += (i ? ", " : "") + std::to_string(i + 1);
        axes += "]\n";
    }
    test::expect_input_error([&] { load_sweep(write_sweep(dir, axes), {}); },
                             {"sweep.toml", "256 x 256", "more than the limit of 10000"});
    const std::string message = test::expect_input_error(
        [&] {
            load_sweep(write_sweep(dir, "[axes]\n\"thermal.deadband_c\" = [5.0,\n  0.0]\n"), {});
        },
        {"sweep.toml:7:3: case 1", "deadband_c = 0 is out of range"});
    EXPECT_EQ(message.find("paper.toml"), std::string::npos) << message;
}

// EWHFLEX_DATA_DIR is taken only when it names a folder with both the classes table and the
// default scenario; a folder with one of them stops the run and says what it lacks.
TEST(DataLocation, TheEnvironmentMustNameAFolderWithTheData) {
    struct RestoreEnvironment {
        std::optional<std::string> saved;
        ~RestoreEnvironment() {
            if (saved)
                ::setenv("EWHFLEX_DATA_DIR", saved->c_str(), 1);
            else
                ::unsetenv("EWHFLEX_DATA_DIR");
        }
    };
    const char* before = std::getenv("EWHFLEX_DATA_DIR");
    const RestoreEnvironment restore{before ? std::optional<std::string>(before) : std::nullopt};
    const std::filesystem::path data = data_dir().path;
    test::TempDir dir;
    std::filesystem::copy(data / "ewh_classes.csv", dir.path() / "ewh_classes.csv");
    ::setenv("EWHFLEX_DATA_DIR", dir.path().c_str(), 1);
    test::expect_input_error([] { find_data_dir(); },
                             {"EWHFLEX_DATA_DIR", "holds no ewhflex data"});
    std::filesystem::create_directories(dir.path() / "scenarios");
    std::filesystem::copy(data / "scenarios" / "paper.toml", dir.path() / "scenarios");
    const Location found = find_data_dir();
    EXPECT_EQ(found.found_by, "EWHFLEX_DATA_DIR");
    EXPECT_EQ(found.path, dir.path());
}

TEST(Memory, TheEstimateGrowsWithReplicasMonthsAndTypesAndRefusesWhatCannotFit) {
    const Scenario small = test::small_paper_scenario(64, 200, {2});
    Scenario large = small;
    large.run().replicas = 1000;
    large.run().heaters = 100000000;
    large.run().months = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const Inputs& in = test::paper_inputs();
    EXPECT_LT(estimated_run_bytes(small, in, 2), estimated_run_bytes(large, in, 2));
    // What a sweep's cache keeps of a run: every type's tallies of every month and operating
    // condition, for the full sample and for each replica.
    Scenario two_months = small;
    two_months.run().months = {2, 8};
    const ModelRun r = run_model(two_months, in, kernels::select_kernel(""));
    const double kept = (replicas_used(two_months.run()) + 1.0) * double(r.tallies.types()) *
                        double(r.tallies.months()) * OPERATING_CONDITIONS *
                        double(sizeof(ConditionTally));
    EXPECT_GE(double(estimated_cached_bytes(two_months, in)), kept);
    ASSERT_TRUE(available_memory_bytes().has_value());
    // In bytes (MemAvailable is in KiB): between a thousandth of the memory and all of it.
    const double total = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
    EXPECT_LE(double(*available_memory_bytes()), total);
    EXPECT_GT(double(*available_memory_bytes()), total / 1000);
    check_memory(run_memory_estimate(small, in, 2), "x.toml", "this run");
    test::expect_input_error(
        [] {
            check_memory({{{"everything", "less", 1.9e19}}}, "x.toml", "this run");
        },
        {"x.toml", "GiB of memory", "everything", "expected less"});
}

// Events add their tallies to the estimate (types in flight and area sums) and to what a
// sweep caches; the types run at once are between one and the thread count, and fewer when
// their tallies grow.
TEST(Memory, EventsCountTheirTalliesAndBoundTheTypesInFlight) {
    Scenario plain = test::small_paper_scenario(100000, 200, {2, 5, 8, 11});
    Scenario events = plain;
    events.activation().present = true;
    events.activation().activation_start_step_min = 60;
    events.activation().activation_windows_min = {60, 240};
    const Inputs& in = test::paper_inputs();
    EXPECT_LT(estimated_run_bytes(plain, in, 2), estimated_run_bytes(events, in, 2));
    EXPECT_LT(estimated_cached_bytes(plain, in), estimated_cached_bytes(events, in));
    Scenario few = events;  // a few MB of event tallies per type
    few.activation().activation_start_step_min = 0;
    EXPECT_EQ(event_types_in_flight(few, in, 1), 1);
    EXPECT_EQ(event_types_in_flight(few, in, 2), 2);
    Scenario huge = events;
    huge.run().replicas = 100000;
    huge.run().months = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    huge.activation().activation_start_step_min = 1;
    EXPECT_EQ(event_types_in_flight(huge, in, 64), 1);
}

// Issue 20 class 4: the estimate names its largest part, the process's limits bound it, and a
// bad_alloc anywhere is reported as memory running out, with what to reduce, exit 2.
TEST(Memory, TheLargestPartIsNamedAndProcessLimitsCount) {
    const Inputs& in = test::paper_inputs();
    Scenario replicas = test::small_paper_scenario(64000, 200, {2, 8});
    replicas.run().replicas = 1000;
    EXPECT_NE(run_memory_estimate(replicas, in, 2).largest().what.find("replica sets"),
              std::string::npos);
    Scenario events = test::small_paper_scenario(640, 200, {2, 8});
    events.activation().present = true;
    events.activation().activation_start_step_min = 1;
    events.activation().activation_windows_min = {60, 120, 180, 240};
    const MemoryEstimate e = run_memory_estimate(events, in, 2);
    EXPECT_NE(e.largest().what.find("event tallies of"), std::string::npos) << e.largest().what;
    EXPECT_NE(e.largest().reduce.find("activation.start_step_min"), std::string::npos);
    double sum = 0;
    for (const MemoryPart& part : e.parts) sum += part.bytes;
    EXPECT_EQ(e.total(), std::uint64_t(sum));
    EXPECT_EQ(e.total(), estimated_run_bytes(events, in, 2));

    // No tighter limit than MemAvailable can be reported as larger than it. MemAvailable moves
    // while other processes run: read it before and after, and allow what it moved since.
    const std::uint64_t available_before = *available_memory_bytes();
    const auto limit = memory_limit();
    const std::uint64_t available_after = *available_memory_bytes();
    ASSERT_TRUE(limit.has_value());
    const std::uint64_t moved = available_before > available_after
                                    ? available_before - available_after
                                    : available_after - available_before;
    EXPECT_LE(limit->bytes, std::max(available_before, available_after) + moved);
    check_memory(e, "x.toml", "this run");
    const ErrorReport report = report_of(std::make_exception_ptr(std::bad_alloc()));
    EXPECT_EQ(report.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(report.message.find("memory ran out"), std::string::npos) << report.message;
    EXPECT_NE(report.message.find("event tallies"), std::string::npos) << report.message;
    EXPECT_EQ(report_of(std::make_exception_ptr(std::runtime_error("x"))).exit_code, EXIT_INTERNAL);
    EXPECT_EQ(report_of(std::make_exception_ptr(InputError("f", 1, 2, "m"))).message,
              "error: f:1:2: m");
}

// cgroup limits, v2 and v1, from the process's cgroup up to the root; "max" is no limit.
TEST(Memory, CgroupLimitsOfEveryAncestorBound) {
    test::TempDir dir;
    const auto put = [&](const std::string& path, const std::string& text) {
        std::filesystem::create_directories((dir.path() / path).parent_path());
        std::ofstream(dir.path() / path) << text;
    };
    put("proc_v2", "0::/jobs/one\n");
    put("sys/jobs/one/memory.max", "max\n");
    put("sys/jobs/one/memory.current", "100\n");
    put("sys/jobs/memory.max", "1000\n");
    put("sys/jobs/memory.current", "400\n");
    const auto v2 = cgroup_memory_room(dir.path() / "proc_v2", dir.path() / "sys");
    ASSERT_TRUE(v2.has_value());
    EXPECT_EQ(v2->bytes, 600u);
    EXPECT_NE(v2->name.find("memory.max of /jobs"), std::string::npos) << v2->name;
    put("proc_v1", "9:cpu:/\n4:memory:/box\n0::/\n");
    put("sys/memory/box/memory.limit_in_bytes", "9223372036854771712\n");  // no limit
    put("sys/memory/memory.limit_in_bytes", "5000\n");
    put("sys/memory/memory.usage_in_bytes", "6000\n");  // over the limit: no room
    const auto v1 = cgroup_memory_room(dir.path() / "proc_v1", dir.path() / "sys");
    ASSERT_TRUE(v1.has_value());
    EXPECT_EQ(v1->bytes, 0u);
    put("proc_none", "0::/free\n");
    EXPECT_FALSE(cgroup_memory_room(dir.path() / "proc_none", dir.path() / "sys").has_value());
}

// Issue 20 class 7: start_step_min = 0 means "the start_min list", beside it and as an axis.
TEST(Activation, StartStepZeroBesideStartMinUsesTheList) {
    test::TempDir dir;
    const std::string data = data_dir().path.string();
    const std::string head = "[run]\nheaters = 64\n[activation]\nstart_min = [60, 1020]\n";
    EXPECT_EQ(load_scenario(dir.write("a.toml", head + "start_step_min = 0\n"))
                  .activation()
                  .activation_starts(),
              (std::vector<int>{60, 1020}));
    test::expect_input_error(
        [&] { load_scenario(dir.write("b.toml", head + "start_step_min = 720\n")); },
        {"b.toml:5", "start_step_min = 720", "not both"});
    const Sweep sweep = load_sweep(
        dir.write("s.toml", "scenario = \"" + data +
                                "/scenarios/activation.toml\"\n[set]\n\"run.heaters\" = 64\n"
                                "\"activation.start_min\" = [1020]\n[axes]\n"
                                "\"activation.start_step_min\" = [0]\n\"run.seed\" = [1, 2]\n"),
        {});
    ASSERT_EQ(sweep.size(), 2u);
    EXPECT_EQ(sweep.build(1).scenario.activation().activation_starts(), (std::vector<int>{1020}));
}

// Issue 20 class 11: messages name what is at fault, and stay bounded.
TEST(Messages, NameTheValueTheLineEndsAndTheRange) {
    test::TempDir dir;
    test::expect_input_error(
        [&] { load_scenario(dir.write("t.toml", "[run]\nareas = [\"Sicily\",\n  \"Sicily\"]\n")); },
        {"t.toml:3:3", "run.areas lists 'Sicily' twice", "first at 2:10"});
    test::expect_input_error(
        [&] { load_scenario(dir.write("m.toml", "[run]\nmonths = [2, 8, 2]\n")); },
        {"m.toml:2:17", "run.months lists 2 twice"});
    test::expect_input_error([&] { CsvTable::read(dir.write("cr.csv", "a,b\r1,2\r3,4\r")); },
                             {"cr.csv:1", "CR-only line ends"});
    const CsvTable big = CsvTable::read(dir.write("big.csv", "a,b\n1e400,99999999999\n"));
    test::expect_input_error([&] { big.number(big.rows()[0], 0); },
                             {"big.csv:2:1", "'1e400' is out of range"});
    test::expect_input_error([&] { big.integer_in(big.rows()[0], 1, 0, 23); },
                             {"big.csv:2:2", "out of range, expected 0 to 23"});
    std::vector<std::string> names;
    for (int i = 0; i < 1000000; ++i) names.push_back("Area" + std::to_string(i));
    const std::vector<std::string> close = closest_names("Area17x", names, 5);
    ASSERT_EQ(close.size(), 5u);
    EXPECT_EQ(close[0], "Area17");
    // A dangling symbolic link as --out is named as one.
    std::filesystem::create_symlink(dir.path() / "nowhere", dir.path() / "out");
    test::expect_input_error([&] { OutputDir out(dir.path() / "out"); },
                             {"dangling symbolic link", "nowhere"});
}

// An output name taken by a folder is refused before anything is written.
TEST(OutputGuard, RefusesOutputNamesTakenByFolders) {
    test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "out" / "energy.csv");
    test::expect_input_error(
        [&] { refuse_outputs_that_cannot_be_replaced(run_output_paths(dir.path() / "out")); },
        {"energy.csv", "is a folder", "nothing was written"});
    refuse_outputs_that_cannot_be_replaced(run_output_paths(dir.path() / "empty"));
    // A commit refused after an earlier one says what the earlier one wrote.
    OutputDir out(dir.path() / "late");
    out.stage("sweep.json", "{}\n");
    out.commit();
    std::filesystem::create_directories(dir.path() / "late" / "cases.csv");
    out.stage("cases.csv", "case\n");
    const std::string message =
        test::expect_input_error([&] { out.commit(); }, {"only sweep.json was written"});
    EXPECT_EQ(message.find("nothing was written"), std::string::npos) << message;
}

// An error in a sweep's base scenario keeps its line and column there (a copied TOML table
// has no source positions: every case parses the base).
TEST(SweepHardening, AnErrorInTheBaseScenarioKeepsItsLineAndColumn) {
    test::TempDir dir;
    const std::string data = data_dir().path.string();
    std::string base = read_file(data + "/scenarios/paper.toml");
    const auto at = base.find("cooled_share");
    ASSERT_NE(at, std::string::npos);
    const auto end = base.find('\n', at);
    base.replace(at, end - at, "cooled_share = 7");
    const auto line = std::count(base.begin(), base.begin() + std::ptrdiff_t(at), '\n') + 1;
    std::filesystem::create_directories(dir.path() / "scenarios");
    std::ofstream(dir.path() / "scenarios" / "base.toml") << base;
    for (const char* f :
         {"ewh_classes.csv", "areas.csv", "ambient_zone_month_hour.csv", "cold_water_monthly.csv"})
        std::filesystem::copy(data + "/" + f, dir.path() / f);
    std::filesystem::copy(data + "/hot_water", dir.path() / "hot_water",
                          std::filesystem::copy_options::recursive);
    test::expect_input_error(
        [&] {
            load_sweep(dir.write("s.toml",
                                 "scenario = \"scenarios/base.toml\"\n[axes]\n"
                                 "\"run.seed\" = [1, 2]\n"),
                       {});
        },
        {"base.toml:" + std::to_string(line) + ":16:", "cooled_share = 7", "case 0"});
}

}  // namespace
}  // namespace ewhflex
