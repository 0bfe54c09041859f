// Helpers shared by the test files: temporary folders, InputError expectations and the
// paper scenario loaded once per process.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "input_error.hpp"
#include "inputs.hpp"
#include "kernel_table.hpp"
#include "scenario.hpp"

namespace ewhflex::test {

// A fresh folder per test (ctest may run tests of this binary in parallel processes).
class TempDir {
  public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string("ewhflex_") + (info ? info->test_suite_name() : "x") + "_" +
                           (info ? info->name() : "y") + "_" + std::to_string(::getpid());
        for (char& c : name)
            if (c == '/') c = '_';
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const auto p = path_ / name;
        std::ofstream out(p, std::ios::binary);
        out << text;
        return p;
    }

  private:
    std::filesystem::path path_;
};

// Runs `f`, expects an InputError, and checks that its message contains every fragment.
// Returns the message for further checks.
inline std::string expect_input_error(const std::function<void()>& f,
                                      std::initializer_list<std::string> fragments) {
    try {
        f();
    } catch (const InputError& e) {
        const std::string message = e.what();
        for (const std::string& fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos)
                << "message lacks '" << fragment << "': " << message;
        return message;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected InputError, nothing was thrown";
    return {};
}

// A CSV cell as the number it must be, whole (a failure names the cell otherwise).
inline double csv_number(const std::string& cell) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    EXPECT_TRUE(ec == std::errc{} && end == cell.data() + cell.size()) << cell;
    return v;
}

inline const Scenario& paper_scenario() {
    static const Scenario s = load_scenario(default_scenario_path());
    return s;
}

// The paper's case with dispatches and every product preset (data/scenarios/products.toml).
inline const Scenario& products_scenario() {
    static const Scenario s =
        load_scenario(default_scenario_path().parent_path() / "products.toml");
    return s;
}

// The paper's scenario made small enough for a test: N heaters, L T_0^min profiles, months.
Scenario small_paper_scenario(long heaters, long t0min_profiles, std::vector<int> months);

// `s` with [activation] on: an up and a down event from one start, with one window and
// horizon (docs/model.md §19).
Scenario with_events(Scenario s, int start_min, int window_min, int horizon_min);

// A test over every compiled kernel: derive the suite from KernelTest, use kernel() in the
// body, and INSTANTIATE_TEST_SUITE_P(Kernels, X, every_kernel(), kernel_name). A kernel this
// CPU or OS cannot run is skipped before the body, with its name.
class KernelTest : public ::testing::TestWithParam<std::size_t> {
  protected:
    void SetUp() override {
        if (!kernel().available())
            GTEST_SKIP() << "kernel '" << kernel().name << "' is not supported on this CPU/OS";
    }
    const kernels::Kernel& kernel() const { return kernels::kernel_table()[GetParam()]; }
};

// The parameters of a KernelTest (indices into kernels::kernel_table()) and their names.
inline auto every_kernel() {
    return ::testing::Range<std::size_t>(0, kernels::kernel_table().size());
}
inline std::string kernel_name(const ::testing::TestParamInfo<std::size_t>& info) {
    return std::string(kernels::kernel_table()[info.param].name);
}

// One condition of a block through minutes [begin, end) with a kernel's step function;
// on_count null is warm-up.
inline void step_one(kernels::StepBlockFn step, const kernels::StepParams& p,
                     const kernels::HouseholdBlock& hh, kernels::ThermalBlock& st,
                     const float* flow_rows, int begin, int end, std::int32_t* on_count) {
    const kernels::BlockCondition condition{&p, &st, on_count};
    step(hh, flow_rows, {begin, end}, &condition, 1);
}

inline const Inputs& paper_inputs() {
    static const Inputs in = load_inputs(paper_scenario());
    return in;
}

inline const EwhClass& class_named(const Inputs& in, const std::string& name) {
    for (const EwhClass& c : in.classes)
        if (c.name == name) return c;
    throw std::out_of_range("no class " + name);
}

inline std::size_t zone_index(const Inputs& in, const std::string& zone) {
    for (std::size_t z = 0; z < in.zones.size(); ++z)
        if (in.zones[z] == zone) return z;
    throw std::out_of_range("no zone " + zone);
}

}  // namespace ewhflex::test
