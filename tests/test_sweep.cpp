// Sweeps (engine/sweep.hpp): Cartesian expansion of the axes, overrides, paths relative to the
// sweep file, bad definitions, resume after an interruption with identical bytes, refusal to
// mix definitions, and reuse of simulations between cases that differ only in areas.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "data_location.hpp"
#include "file_access.hpp"
#include "model_run.hpp"
#include "sweep.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

std::filesystem::path write_sweep(const test::TempDir& dir, const std::string& axes) {
    const std::string data = data_dir().path.string();
    return dir.write("sweep.toml", "scenario = \"" + data +
                                       "/scenarios/paper.toml\"\n[set]\n"
                                       "\"run.heaters\" = 128\n\"run.t0min_profiles\" = 200\n"
                                       "\"run.warmup_days\" = 1\n\"run.replicas\" = 2\n[axes]\n" +
                                       axes);
}

const auto NO_OVERRIDES = [](Scenario&) {};

TEST(Sweep, ExpandsTheCartesianProductWithOverridesAndRelativePaths) {
    test::TempDir dir;
    std::filesystem::copy(data_dir().path.string() + "/hot_water/en12831_3.csv",
                          dir.path() / "profile.csv");
    const Sweep sw = load_sweep(
        write_sweep(dir,
                    "\"room.cooled_share\" = [0.1, 0.2, 0.3]\n"
                    "\"data.hot_water_share\" = [\"profile.csv\", \"" +
                        data_dir().path.string() + "/hot_water/dhwcalc_weekday.csv\"]\n"),
        NO_OVERRIDES);
    ASSERT_EQ(sw.axes.size(), 2u);
    EXPECT_EQ(sw.axes[0], "data.hot_water_share");  // axes in key order
    EXPECT_EQ(sw.axes[1], "room.cooled_share");
    ASSERT_EQ(sw.cases.size(), 6u);
    for (const SweepCase& c : sw.cases) {
        EXPECT_EQ(c.scenario.heaters, 128);  // [set] reaches every case
        EXPECT_EQ(c.scenario.warmup_days, 1);
    }
    // last axis fastest
    EXPECT_DOUBLE_EQ(sw.cases[0].scenario.cooled_share, 0.1);
    EXPECT_DOUBLE_EQ(sw.cases[1].scenario.cooled_share, 0.2);
    EXPECT_DOUBLE_EQ(sw.cases[3].scenario.cooled_share, 0.1);
    EXPECT_EQ(sw.cases[0].scenario.hot_water_share_csv,
              (dir.path() / "profile.csv").lexically_normal());
    EXPECT_EQ(sw.cases[4].values[0], data_dir().path.string() + "/hot_water/dhwcalc_weekday.csv");
    EXPECT_EQ(sw.cases[0].values[0], "profile.csv");  // shown as written
}

TEST(Sweep, RejectsUnknownParametersEmptyAxesAndBadCaseValues) {
    test::TempDir dir;
    test::expect_input_error(
        [&] { load_sweep(write_sweep(dir, "\"room.coold_share\" = [0.1]\n"), NO_OVERRIDES); },
        {"sweep.toml", "room.coold_share", "did you mean 'room.cooled_share'"});
    test::expect_input_error(
        [&] { load_sweep(write_sweep(dir, "\"room.cooled_share\" = []\n"), NO_OVERRIDES); },
        {"sweep.toml", "non-empty array"});
    test::expect_input_error(
        [&] { load_sweep(write_sweep(dir, "\"run.months\" = [[2], [13]]\n"), NO_OVERRIDES); },
        {"sweep.toml", "case 1", "run.months = 13", "13"});
}

TEST(Sweep, ResumesAfterAnInterruptionWithIdenticalBytesAndRefusesAnotherDefinition) {
    test::TempDir dir;
    const Sweep sw = load_sweep(
        write_sweep(dir,
                    "\"run.months\" = [[2], [8]]\n\"run.areas\" = [[\"Sicily\"], [\"Italy\"]]\n"),
        NO_OVERRIDES);
    const kernels::Kernel& k = kernels::select_kernel("");
    const auto whole = dir.path() / "whole";
    const auto resumed = dir.path() / "resumed";
    // The closing message lists what run_sweep returns: every file of the folder.
    std::vector<std::string> written = run_sweep(sw, whole, k, 2, {}), on_disk;
    for (const auto& entry : std::filesystem::directory_iterator(whole))
        if (entry.is_regular_file()) on_disk.push_back(entry.path().filename().string());
    std::sort(written.begin(), written.end());
    std::sort(on_disk.begin(), on_disk.end());
    EXPECT_EQ(written, on_disk);
    run_sweep(sw, resumed, k, 2, {});
    // An interruption during case 2: its folder has files but no completion marker, and the
    // combined tables were never written.
    std::filesystem::remove(resumed / "cases" / "0002" / "manifest.json");
    std::ofstream(resumed / "cases" / "0002" / "profiles.csv") << "half-written";
    for (const char* t :
         {"cases.csv", "profiles.csv", "flexibility.csv", "subaggregates.csv", "energy.csv"})
        std::filesystem::remove(resumed / t);
    int skipped = 0, ran = 0;
    SweepProgress count;
    count.on_case_done = [&](const SweepCase&, bool was_done, int, int) {
        (was_done ? skipped : ran)++;
    };
    run_sweep(sw, resumed, k, 2, count);
    EXPECT_EQ(skipped, 3);
    EXPECT_EQ(ran, 1);
    for (const char* t :
         {"cases.csv", "profiles.csv", "flexibility.csv", "subaggregates.csv", "energy.csv"})
        EXPECT_EQ(read_file(whole / t), read_file(resumed / t)) << t;
    EXPECT_NE(read_file(whole / "cases.csv")
                  .find("case,run.areas,run.months\n0,Sicily,2\n1,Sicily,8\n2,Italy,2\n"),
              std::string::npos);

    Sweep other = sw;
    other.definition_sha256 =
        load_sweep(write_sweep(dir, "\"run.months\" = [[2], [9]]\n"), NO_OVERRIDES)
            .definition_sha256;
    test::expect_input_error([&] { run_sweep(other, whole, k, 2, {}); },
                             {"different sweep definition"});
    // Without sweep.json (removed by hand) a case folder still counts as done only for its own
    // case's definition: with another seed every case runs again.
    std::filesystem::remove(whole / "sweep.json");
    const Sweep reseeded = load_sweep(
        write_sweep(dir,
                    "\"run.months\" = [[2], [8]]\n\"run.areas\" = [[\"Sicily\"], [\"Italy\"]]\n"),
        [](Scenario& s) { s.seed += 1; });
    skipped = ran = 0;
    run_sweep(reseeded, whole, k, 2, count);
    EXPECT_EQ(skipped, 0);
    EXPECT_EQ(ran, 4);
}

TEST(Sweep, CasesThatDifferOnlyInAreasShareSimulations) {
    const Scenario s = test::small_paper_scenario(256, 500, {5});
    const Inputs& in = test::paper_inputs();
    const kernels::Kernel& k = kernels::select_kernel("");
    SimulationCache cache;
    Scenario sicily = s, italy = s;
    sicily.areas = {"Sicily"};
    italy.areas = {"Italy"};
    run_model(sicily, in, k, {}, &cache);
    EXPECT_EQ(cache.hits(), 0);
    const ModelRun cached = run_model(italy, in, k, {}, &cache);
    EXPECT_EQ(cache.hits(), 12);  // Sicily's zones B-E x 3 classes; zone F is new
    const ModelRun fresh = run_model(italy, in, k);
    for (std::size_t t = 0; t < fresh.types.size(); ++t)
        EXPECT_EQ(cached.tallies(t, 0, BASE).on, fresh.tallies(t, 0, BASE).on);
    EXPECT_EQ(cached.area_months[0].flex[0][5].flex_mw, fresh.area_months[0].flex[0][5].flex_mw);
}

}  // namespace
}  // namespace ewhflex
