// When a minute's power is counted (docs/model.md section 2, step 6): the power of minute m is
// the thermostat state q held during the step, before the thermostat acts on the new
// temperature. Checked on a single heater, minute by minute over a day with draws that make
// it switch on and off many times, for the reference and every SIMD kernel; and the same day
// stepped in one call, alone or together with other conditions, counts the same minutes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <vector>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "kernel_table.hpp"
#include "kernels.hpp"
#include "model_run.hpp"
#include "scenario.hpp"
#include "test_support.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

constexpr double ROOM_C = 21.0;  // inside the room thresholds below: T_e = ambient

using Rows = std::vector<float, xsimd::aligned_allocator<float, 64>>;

// One heater (lane 0, the only active lane) of the 80 l class at set-point `setpoint_c`,
// with a draw of 5 min at 9 l/min every 97 minutes: it cools through the band, switches on,
// heats up and switches off again many times a day.
struct SingleHeater {
    kernels::StepParams p{};
    kernels::HouseholdBlock hh{};
    kernels::ThermalBlock st{};
    Rows flows;
    double cold_c = 0.0;

    explicit SingleHeater(double setpoint_c)
        : flows(std::size_t(MINUTES_PER_DAY + 16) * BLOCK_HEATERS, 0.0f) {
        const Inputs& in = test::paper_inputs();
        cold_c = in.cold_water_c[0];
        HourlyProfile ambient{};
        ambient.fill(ROOM_C);
        p = make_step_params(test::paper_scenario(), test::class_named(in, "80l"), cold_c, ambient,
                             setpoint_c);
        for (int i = 0; i < BLOCK_HEATERS; ++i) {
            hh.room_min_c[i] = 18.0f;
            hh.room_max_c[i] = 26.0f;
            hh.cooled[i] = 0.0f;
            st.hot_fraction[i] = 1.0f;
        }
        hh.active_heaters = 1;
        st.theta_c[0] = 1.0f;
        for (int m = 7; m < MINUTES_PER_DAY; m += 97)
            for (int k = 0; k < 5; ++k)
                for (int i = 0; i < BLOCK_HEATERS; ++i)
                    flows[std::size_t(m + k) * BLOCK_HEATERS + std::size_t(i)] = 9.0f;
    }
};

// eq. (1) in double for one minute from the float state, with heating q.
double euler_theta(const SingleHeater& h, double theta, double hot_flow, int q) {
    const Scenario& s = test::paper_scenario();
    const EwhClass& c = test::class_named(test::paper_inputs(), "80l");
    const double cap = s.water().water_specific_heat * c.capacity_l * s.water().water_density;
    const double t = double(h.p.setpoint_c) + theta;
    const double next = t + s.water().step_s * (-(t - ROOM_C) / (c.shell_resistance_c_per_w * cap) -
                                                hot_flow / (60.0 * c.capacity_l) * (t - h.cold_c) +
                                                q * c.power_w / cap);
    return next - double(h.p.setpoint_c);
}

struct Trace {
    std::array<std::int32_t, MINUTES_PER_DAY> on{};  // on_count of each minute
    std::array<float, MINUTES_PER_DAY> theta{};      // theta after each minute
    int switched_on = 0, switched_off = 0;
};

// The day stepped minute by minute with `k`, checking each minute's count and heating
// against the state held before it.
Trace minute_by_minute(const kernels::Kernel& k, double setpoint_c) {
    SingleHeater h(setpoint_c);
    Trace t;
    for (int m = 0; m < MINUTES_PER_DAY; ++m) {
        const kernels::ThermalBlock before = h.st;
        const int q_before = int(before.on[0]);
        test::step_one(k.step_block, h.p, h.hh, h.st, h.flows.data(), m, m + 1, t.on.data());
        const int q_after = int(h.st.on[0]);
        SCOPED_TRACE(testing::Message() << "minute " << m << ", q " << q_before << " -> " << q_after
                                        << ", theta " << h.st.theta_c[0]);
        // The minute's power is the state held during it.
        EXPECT_EQ(t.on[std::size_t(m)], q_before);
        // ... and so is its heating: the heat term (0.2 K) dwarfs the rounding bound.
        const double hot = double(h.st.hot_fraction[0]) * h.flows[std::size_t(m) * BLOCK_HEATERS];
        EXPECT_NEAR(h.st.theta_c[0], euler_theta(h, before.theta_c[0], hot, q_before), 1e-4);
        // The thermostat acts on the new temperature (eq. 2).
        const float theta = h.st.theta_c[0];
        const bool want_on =
            theta < -h.p.half_band_c || (q_before == 1 && theta <= h.p.half_band_c);
        EXPECT_EQ(q_after, int(want_on));
        t.switched_on += q_before == 0 && q_after == 1;
        t.switched_off += q_before == 1 && q_after == 0;
        t.theta[std::size_t(m)] = theta;
    }
    return t;
}

class SwitchingTiming : public test::KernelTest {};

TEST_P(SwitchingTiming, PowerOfAMinuteIsTheStateHeldDuringIt) {
    for (const double setpoint : {65.0, 56.0}) {
        SCOPED_TRACE(testing::Message() << "set-point " << setpoint);
        const Trace t = minute_by_minute(kernel(), setpoint);
        // The day exercised what is checked: many switches each way.
        EXPECT_GE(t.switched_on, 5);
        EXPECT_GE(t.switched_off, 5);
        // Bit for bit the reference's trajectory.
        const Trace ref = minute_by_minute(kernels::select_kernel("reference"), setpoint);
        EXPECT_EQ(t.on, ref.on);
        for (int m = 0; m < MINUTES_PER_DAY; ++m)
            ASSERT_EQ(std::bit_cast<std::uint32_t>(t.theta[std::size_t(m)]),
                      std::bit_cast<std::uint32_t>(ref.theta[std::size_t(m)]))
                << "minute " << m;
    }
}

// The whole day in one call, four conditions at once (set-points 65, 56, 70, 60; a pass of
// four on the SIMD kernels), with the first half as warm-up and the rest measured: each
// condition counts exactly the minutes that minute-by-minute stepping counts, and nothing in
// warm-up.
TEST_P(SwitchingTiming, OneCallCountsTheSameMinutesForEveryCondition) {
    const std::array<double, 4> setpoints{65.0, 56.0, 70.0, 60.0};
    std::vector<SingleHeater> heaters;
    for (double sp : setpoints) heaters.emplace_back(sp);
    std::array<std::array<std::int32_t, MINUTES_PER_DAY>, 4> counts{};
    constexpr int HALF = MINUTES_PER_DAY / 2;
    for (const bool measured : {false, true}) {
        std::array<kernels::BlockCondition, 4> cond{};
        for (std::size_t c = 0; c < 4; ++c)
            cond[c] = {&heaters[c].p, &heaters[c].st, measured ? counts[c].data() : nullptr};
        kernel().step_block(
            heaters[0].hh, heaters[0].flows.data(),
            measured ? kernels::MinuteRange{HALF, MINUTES_PER_DAY} : kernels::MinuteRange{0, HALF},
            cond.data(), 4);
    }
    for (std::size_t c = 0; c < 4; ++c) {
        SCOPED_TRACE(testing::Message() << "set-point " << setpoints[c]);
        const Trace alone = minute_by_minute(kernels::select_kernel("reference"), setpoints[c]);
        for (int m = 0; m < MINUTES_PER_DAY; ++m)
            ASSERT_EQ(counts[c][std::size_t(m)], m < HALF ? 0 : alone.on[std::size_t(m)])
                << "minute " << m;
        EXPECT_EQ(std::bit_cast<std::uint32_t>(heaters[c].st.theta_c[0]),
                  std::bit_cast<std::uint32_t>(alone.theta[MINUTES_PER_DAY - 1]));
    }
}

// Every entry of the table runs a kernel of its own: the tests over every kernel would not
// notice an entry that ran another kernel (say the reference) under its name.
TEST(KernelTable, EachEntryRunsItsOwnKernel) {
    const auto table = kernels::kernel_table();
    for (std::size_t i = 0; i < table.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) {
            EXPECT_NE(table[i].step_block, table[j].step_block)
                << table[i].name << " and " << table[j].name;
            EXPECT_NE(table[i].philox_batch, table[j].philox_batch)
                << table[i].name << " and " << table[j].name;
            EXPECT_NE(table[i].name, table[j].name);
        }
    EXPECT_EQ(kernels::select_kernel("reference").step_block, kernels::step_block_reference);
    EXPECT_EQ(kernels::select_kernel("reference").philox_batch, kernels::philox_batch_reference);
}

// The rows are best first (kernels/CMakeLists.txt's order: more lanes first), the reference
// last, and "best" is the first row this processor supports.
TEST(KernelTable, BestFirstAndTheReferenceLast) {
    const auto table = kernels::kernel_table();
    ASSERT_FALSE(table.empty());
    EXPECT_EQ(table.back().name, "reference");
    for (std::size_t i = 1; i < table.size(); ++i)
        EXPECT_GT(table[i - 1].lanes, table[i].lanes)
            << table[i - 1].name << " before " << table[i].name;
    const auto best = std::find_if(table.begin(), table.end(),
                                   [](const kernels::Kernel& k) { return k.available(); });
    ASSERT_NE(best, table.end());
    EXPECT_EQ(kernels::select_kernel("best").name, best->name);
}

INSTANTIATE_TEST_SUITE_P(Kernels, SwitchingTiming, test::every_kernel(), test::kernel_name);

}  // namespace
}  // namespace ewhflex
