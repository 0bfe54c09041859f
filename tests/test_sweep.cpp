// Sweeps (engine/sweep.hpp): Cartesian expansion of the axes, overrides, paths relative to the
// sweep file, bad definitions, resume after an interruption with identical bytes, refusal to
// mix definitions, and reuse of simulations between cases that differ only in areas.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "data_location.hpp"
#include "file_access.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "sha256.hpp"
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

// A case folder is written in one durable commit (write_folder_atomically): afterwards it
// holds exactly the new files and their manifest, whatever it held before, and nothing is
// left staged beside it; a file edited afterwards makes it unreadable, naming the file.
TEST(SweepCaseFolder, IsReplacedWholeInOneCommitAndReadBackAgainstItsManifest) {
    test::TempDir dir;
    const auto folder = dir.path() / "cases" / "0003";
    std::filesystem::create_directories(folder);
    dir.write("cases/0003/profiles.csv", "half-written");
    dir.write("cases/0003/stale.csv", "from an older engine");
    const std::vector<FolderFile> files{{"profiles.csv", "a,b\n1,2\n"}, {"run.json", "{}\n"}};
    write_folder_atomically(folder, files, "fp");
    EXPECT_EQ(OutputDir::incomplete(folder, "fp"), std::nullopt);
    EXPECT_FALSE(std::filesystem::exists(folder / "stale.csv"));
    std::vector<std::string> beside;
    for (const auto& e : std::filesystem::directory_iterator(dir.path() / "cases"))
        beside.push_back(e.path().filename().string());
    EXPECT_EQ(beside, std::vector<std::string>{"0003"});  // no staging folder left
    const std::vector<FolderFile> back = read_committed_folder(folder, "fp");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].name, "profiles.csv");
    EXPECT_EQ(back[0].text, files[0].text);
    EXPECT_EQ(back[1].text, files[1].text);
    EXPECT_THROW(read_committed_folder(folder, "another definition"), std::runtime_error);
    dir.write("cases/0003/profiles.csv", "a,b\n1,3\n");
    try {
        read_committed_folder(folder, "fp");
        ADD_FAILURE() << "an edited file was read";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("profiles.csv does not match the manifest"),
                  std::string::npos)
            << e.what();
    }
}

// A staged file is hashed as it is written, in pieces larger and smaller than its buffer:
// the manifest of a streamed table is the SHA-256 of its bytes.
TEST(SweepCaseFolder, StreamedFilesAreHashedLikeTheirWholeBytes) {
    std::string whole;
    for (int i = 0; whole.size() < (3u << 20); ++i) whole += std::to_string(i) + ",row\n";
    Sha256 pieces;
    for (std::size_t at = 0, n = 1; at < whole.size(); at += n, n = n * 7 % 100003 + 1)
        pieces.update(std::string_view(whole).substr(at, n));
    EXPECT_EQ(pieces.hex(), sha256_hex(whole));
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex("abc"),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    test::TempDir dir;
    {
        OutputDir out(dir.path() / "out");
        StagedFile file = out.open_staged("big.csv");
        for (std::size_t at = 0; at < whole.size(); at += 300000)
            file.append(std::string_view(whole).substr(at, 300000));
        out.stage(file);
        out.commit("fp");
    }
    EXPECT_EQ(read_file(dir.path() / "out" / "big.csv"), whole);
    EXPECT_EQ(OutputDir::incomplete(dir.path() / "out", "fp"), std::nullopt);
}

// A case folder is replaced whole when its case runs, so a sweep refuses an input inside one.
TEST(SweepCaseFolder, AnInputInsideACaseFolderIsRefused) {
    test::TempDir dir;
    const auto out = dir.path() / "out";
    std::filesystem::create_directories(out / "cases" / "0001");
    std::filesystem::copy(data_dir().path / "hot_water" / "en12831_3.csv",
                          out / "cases" / "0001" / "mine.csv");
    const Sweep sw =
        load_sweep(write_sweep(dir, "\"data.hot_water_share\" = [\"out/cases/0001/mine.csv\"]\n"),
                   NO_OVERRIDES);
    test::expect_input_error([&] { run_sweep(sw, out, kernels::select_kernel(""), 1, {}); },
                             {"mine.csv", "case folders", "nothing was written"});
    EXPECT_TRUE(std::filesystem::exists(out / "cases" / "0001" / "mine.csv"));
}

// Cases whose data files have the same bytes share one copy of their inputs.
TEST(Sweep, CasesShareTheInputsOfTheSameFiles) {
    test::TempDir dir;
    const Sweep sw = load_sweep(
        write_sweep(dir, "\"run.seed\" = [1, 2, 3]\n\"data.hot_water_share\" = [\"" +
                             data_dir().path.string() + "/hot_water/en12831_3.csv\", \"" +
                             data_dir().path.string() + "/hot_water/dhwcalc_weekday.csv\"]\n"),
        NO_OVERRIDES);
    ASSERT_EQ(sw.cases.size(), 6u);
    // data.hot_water_share is the first axis, run.seed the fastest
    EXPECT_EQ(sw.cases[0].inputs.get(), sw.cases[2].inputs.get());  // another seed
    EXPECT_NE(sw.cases[0].inputs.get(), sw.cases[3].inputs.get());  // another profile
    EXPECT_EQ(sw.cases[3].inputs.get(), sw.cases[5].inputs.get());
}

}  // namespace
}  // namespace ewhflex
