// Sweeps (engine/sweep/sweep.hpp): Cartesian expansion of the axes, overrides, paths relative to
// the sweep file, bad definitions, resume after an interruption with identical bytes, refusal to
// mix definitions, reuse of simulations between cases that differ only in areas, and cases
// built when needed from a plan whose memory does not grow with the case count.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <fstream>

#include "data_location.hpp"
#include "data_table.hpp"
#include "file_access.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "room_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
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

const std::vector<ScenarioOverride> NO_OVERRIDES;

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
    ASSERT_EQ(sw.size(), 6u);
    for (std::size_t i = 0; i < sw.size(); ++i) {
        const SweepCase c = sw.build(i);
        EXPECT_EQ(c.index, int(i));
        EXPECT_EQ(c.scenario.run().heaters, 128);  // [set] reaches every case
        EXPECT_EQ(c.scenario.run().warmup_days, 1);
    }
    // last axis fastest
    EXPECT_DOUBLE_EQ(sw.build(0).scenario.room().cooled_share, 0.1);
    EXPECT_DOUBLE_EQ(sw.build(1).scenario.room().cooled_share, 0.2);
    EXPECT_DOUBLE_EQ(sw.build(3).scenario.room().cooled_share, 0.1);
    EXPECT_EQ(sw.build(0).scenario.data().hot_water_share_csv,
              (dir.path() / "profile.csv").lexically_normal());
    EXPECT_EQ(sw.build(4).values[0], data_dir().path.string() + "/hot_water/dhwcalc_weekday.csv");
    EXPECT_EQ(sw.build(0).values[0], "profile.csv");  // shown as written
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
        {{"run", "seed", std::make_shared<toml::value<std::int64_t>>(12345), {"test", 0}}});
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
    sicily.run().areas = {"Sicily"};
    italy.run().areas = {"Italy"};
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

// Cases that name the same data files share one copy of their inputs.
TEST(Sweep, CasesShareTheInputsOfTheSameFiles) {
    test::TempDir dir;
    const Sweep sw = load_sweep(
        write_sweep(dir, "\"run.seed\" = [1, 2, 3]\n\"data.hot_water_share\" = [\"" +
                             data_dir().path.string() + "/hot_water/en12831_3.csv\", \"" +
                             data_dir().path.string() + "/hot_water/dhwcalc_weekday.csv\"]\n"),
        NO_OVERRIDES);
    ASSERT_EQ(sw.size(), 6u);
    // data.hot_water_share is the first axis, run.seed the fastest
    EXPECT_EQ(sw.build(0).inputs.get(), sw.build(2).inputs.get());  // another seed
    EXPECT_NE(sw.build(0).inputs.get(), sw.build(3).inputs.get());  // another profile
    EXPECT_EQ(sw.build(3).inputs.get(), sw.build(5).inputs.get());
}

// The products a case checks are read with its inputs: cases of other [dispatch] products
// read other inputs, each its own products, and cases of the same products share them.
TEST(Sweep, CasesOfOtherProductsReadTheirOwnProducts) {
    test::TempDir dir;
    const std::string base = (default_scenario_path().parent_path() / "products.toml").string();
    const Sweep sw =
        load_sweep(dir.write("sweep.toml", "scenario = \"" + base +
                                               "\"\n[set]\n\"run.heaters\" = 128\n[axes]\n"
                                               "\"dispatch.products\" = [[\"fcr\"], [\"mfrr\"]]\n"
                                               "\"run.seed\" = [1, 2]\n"),
                   NO_OVERRIDES);
    ASSERT_EQ(sw.size(), 4u);
    const auto products_of = [&](std::size_t i) {
        std::vector<std::string> names;
        for (const Product& p : sw.build(i).inputs->products) names.push_back(p.name);
        return names;
    };
    EXPECT_EQ(products_of(0), std::vector<std::string>{"fcr"});
    EXPECT_EQ(products_of(2), std::vector<std::string>{"mfrr"});
    EXPECT_EQ(sw.build(0).inputs.get(), sw.build(1).inputs.get());  // another seed
    EXPECT_NE(sw.build(0).inputs.get(), sw.build(2).inputs.get());
}

// After load_sweep() a case is built from the plan and the inputs read then: no data file is
// read again, so a case built later is the one that was checked, whatever the file holds now.
TEST(Sweep, CasesBuiltAfterLoadingReadNoDataFileAgain) {
    test::TempDir dir;
    std::filesystem::copy(data_dir().path.string() + "/hot_water/en12831_3.csv",
                          dir.path() / "profile.csv");
    const Sweep sw = load_sweep(
        write_sweep(dir, "\"data.hot_water_share\" = [\"profile.csv\"]\n\"run.seed\" = [1, 2]\n"),
        NO_OVERRIDES);
    const std::string fingerprint = sw.build(1).fingerprint;
    std::filesystem::copy(data_dir().path.string() + "/hot_water/dhwcalc_weekday.csv",
                          dir.path() / "profile.csv",
                          std::filesystem::copy_options::overwrite_existing);
    const SweepCase later = sw.build(1);
    EXPECT_EQ(later.fingerprint, fingerprint);
    EXPECT_EQ(later.scenario.run().seed, 2u);
}

// The bytes the heap holds (glibc), or 0 when the allocator does not say (a sanitizer's).
std::size_t heap_in_use() {
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

// What a loaded sweep holds grows with its axes, not with its cases (docs/performance.md,
// "Sweeps at scale"): 10^4 cases hold no more than 200 cases of as many axis values but one
// (the expanded cases held about 5 KB each).
TEST(Sweep, ItsMemoryDoesNotGrowWithTheCaseCount) {
    test::TempDir dir;
    const auto held = [&](int first_axis, int second_axis) {
        std::string axes = "\"run.seed\" = [";
        for (int i = 1; i <= first_axis; ++i) axes += (i > 1 ? ", " : "") + std::to_string(i);
        axes += "]\n\"room.cooled_share\" = [";
        for (int i = 1; i <= second_axis; ++i)
            axes += (i > 1 ? ", " : "") + fmt::format("{}", i / 1000.0);
        const std::filesystem::path file = write_sweep(dir, axes + "]\n");
        const std::size_t before = heap_in_use();
        const Sweep sw = load_sweep(file, NO_OVERRIDES);
        EXPECT_EQ(sw.size(), std::size_t(first_axis) * std::size_t(second_axis));
        return heap_in_use() - before;
    };
    held(2, 2);  // whatever the first load allocates for good (the data folder)
    if (heap_in_use() == 0) GTEST_SKIP() << "the allocator does not report the heap in use";
    const std::size_t small = held(100, 2), large = held(100, 100);
    EXPECT_LT(large, small + 64 * 1024)
        << "10^4 cases hold " << large << " B, 200 cases " << small << " B";
}

}  // namespace
}  // namespace ewhflex
