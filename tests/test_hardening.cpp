// The hardening of inputs and outputs (docs/robustness.md): bounded and escaped quotes in
// messages, the TOML nesting bound, what "cannot read" means, output-folder locking,
// staging, manifests and leftovers, outputs that are inputs, sweep fingerprints, labels,
// case limits, the data folder named by the environment and the memory estimate.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "data_location.hpp"
#include "file_access.hpp"
#include "memory_estimate.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "output_guard.hpp"
#include "run_files.hpp"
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
    const Sweep before = load_sweep(sweep_file, [](Scenario&) {});
    EXPECT_EQ(before.cases[2].values[0],
              "0.30000000000000004");  // axes in key order  // shortest round trip
    std::string areas = read_file(dir.path() / "areas.csv");
    areas.replace(areas.find("934.76"), 6, "934.77");  // installed_mw of Sicily
    std::ofstream(dir.path() / "areas.csv", std::ios::trunc) << areas;
    const Sweep after = load_sweep(sweep_file, [](Scenario&) {});
    EXPECT_NE(before.definition_sha256, after.definition_sha256);
    EXPECT_NE(before.cases[0].fingerprint, after.cases[0].fingerprint);
    EXPECT_NE(std::find(before.inputs.begin(), before.inputs.end(),
                        (dir.path() / "areas.csv").lexically_normal()),
              before.inputs.end());

    const Sweep overridden = load_sweep(sweep_file, [](Scenario& s) { s.seed = 5; });
    EXPECT_EQ(overridden.cases[0].values[1], "5");  // the seed that ran, not the axis's 1
    EXPECT_NE(overridden.cases[0].fingerprint, before.cases[0].fingerprint);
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
    test::expect_input_error([&] { load_sweep(write_sweep(dir, axes), [](Scenario&) {}); },
                             {"sweep.toml", "256 x 256", "more than the limit of 10000"});
    const std::string message = test::expect_input_error(
        [&] {
            load_sweep(write_sweep(dir, "[axes]\n\"thermal.deadband_c\" = [5.0,\n  0.0]\n"),
                       [](Scenario&) {});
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
    large.replicas = 1000;
    large.heaters = 100000000;
    large.months = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const Inputs& in = test::paper_inputs();
    EXPECT_LT(estimated_run_bytes(small, in, 2), estimated_run_bytes(large, in, 2));
    // What a sweep's cache keeps of a run: every type's tallies of every month and operating
    // condition, for the full sample and for each replica.
    Scenario two_months = small;
    two_months.months = {2, 8};
    const ModelRun r = run_model(two_months, in, kernels::select_kernel(""));
    const double kept = (replicas_used(two_months) + 1.0) * double(r.tallies.types()) *
                        double(r.tallies.months()) * OPERATING_CONDITIONS *
                        double(sizeof(ConditionTally));
    EXPECT_GE(double(estimated_cached_bytes(two_months, in)), kept);
    ASSERT_TRUE(available_memory_bytes().has_value());
    // In bytes (MemAvailable is in KiB): between a thousandth of the memory and all of it.
    const double total = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
    EXPECT_LE(double(*available_memory_bytes()), total);
    EXPECT_GT(double(*available_memory_bytes()), total / 1000);
    check_memory(estimated_run_bytes(small, in, 2), "x.toml", "this run");
    test::expect_input_error([] { check_memory(UINT64_MAX, "x.toml", "this run"); },
                             {"x.toml", "GiB of memory", "MemAvailable"});
}

// Events add their tallies to the estimate (types in flight and area sums) and to what a
// sweep caches; the types run at once are between one and the thread count, and fewer when
// their tallies grow.
TEST(Memory, EventsCountTheirTalliesAndBoundTheTypesInFlight) {
    Scenario plain = test::small_paper_scenario(100000, 200, {2, 5, 8, 11});
    Scenario events = plain;
    events.activation = true;
    events.activation_start_step_min = 60;
    events.activation_windows_min = {60, 240};
    const Inputs& in = test::paper_inputs();
    EXPECT_LT(estimated_run_bytes(plain, in, 2), estimated_run_bytes(events, in, 2));
    EXPECT_LT(estimated_cached_bytes(plain, in), estimated_cached_bytes(events, in));
    Scenario few = events;  // a few MB of event tallies per type
    few.activation_start_step_min = 0;
    EXPECT_EQ(event_types_in_flight(few, in, 1), 1);
    EXPECT_EQ(event_types_in_flight(few, in, 2), 2);
    Scenario huge = events;
    huge.replicas = 100000;
    huge.months = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    huge.activation_start_step_min = 1;
    EXPECT_EQ(event_types_in_flight(huge, in, 64), 1);
}

}  // namespace
}  // namespace ewhflex
