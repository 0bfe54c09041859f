// Every compiled kernel against the scalar reference (docs/model.md §18), bit for bit, on real
// scenario data: the paper's classes, a winter and a summer month, the three operating
// conditions (min-OC from the real T_0^min), real households and draws, minute by minute over
// the whole two-day horizon, for a full and a partial block. The kernel steps all conditions
// in one call, the reference one at a time.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "block_inputs.hpp"
#include "kernel_table.hpp"
#include "kernels.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "t0min.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;
using kernels::ThermalBlock;

constexpr int DAYS = 2;

std::uint32_t bits(float x) {
    return std::bit_cast<std::uint32_t>(x);
}

// First lane whose state differs in any bit, or -1.
int first_difference(const ThermalBlock& a, const ThermalBlock& b, int active) {
    for (int i = 0; i < active; ++i)
        if (bits(a.theta_c[i]) != bits(b.theta_c[i]) || bits(a.on[i]) != bits(b.on[i]) ||
            bits(a.hot_fraction[i]) != bits(b.hot_fraction[i]) ||
            bits(a.was_drawing[i]) != bits(b.was_drawing[i]) ||
            bits(a.episodes[i]) != bits(b.episodes[i]) ||
            bits(a.cold_episodes[i]) != bits(b.cold_episodes[i]))
            return i;
    return -1;
}

std::string describe(const ThermalBlock& a, const ThermalBlock& b, int i) {
    std::ostringstream s;
    s.precision(9);
    s << "lane " << i << ": theta " << a.theta_c[i] << " vs " << b.theta_c[i] << ", on " << a.on[i]
      << " vs " << b.on[i] << ", f " << a.hot_fraction[i] << " vs " << b.hot_fraction[i]
      << ", episodes " << a.episodes[i] << " vs " << b.episodes[i] << ", cold "
      << a.cold_episodes[i] << " vs " << b.cold_episodes[i];
    return s.str();
}

const QuarterVolumes& small_p99() {
    static const QuarterVolumes v = [] {
        const Scenario& s = test::paper_scenario();
        const DrawModel model(s, test::paper_inputs().hot_water_share_percent);
        return quarter_volume_p99_l(model, s.run().seed, 2000);
    }();
    return v;
}

class KernelBitwise : public test::KernelTest {};

// The conditions of one sub-aggregate type stepped together by the kernel, as a run does:
// Feb and Aug under the three operating conditions (min-OC from the real T_0^min) and May
// under base-OC. Seven conditions make passes of 4, 2 and 1 conditions.
struct Condition {
    int month;
    int oc;
};
constexpr std::array<Condition, 7> CONDITIONS = {
    {{2, BASE}, {2, MAX}, {2, MIN}, {8, BASE}, {8, MAX}, {8, MIN}, {5, BASE}}};
constexpr int N_CONDITIONS = int(CONDITIONS.size());
// On the measured day this one is stepped as warm-up, so that one call mixes measured and
// warm-up conditions.
constexpr int UNMEASURED = 5;

TEST_P(KernelBitwise, MatchesReferenceEveryMinuteOnRealData) {
    const kernels::Kernel& tested = kernel();
    const Scenario& s = test::paper_scenario();
    const Inputs& in = test::paper_inputs();
    const DrawModel model(s, in.hot_water_share_percent);
    const double delta = s.thermal().half_band_c();
    long switches = 0, episodes = 0, cold = 0, combinations = 0;

    for (const EwhClass& c : in.classes)
        for (const char* zone : {"B", "E"})
            for (const auto& [first, active] : {std::pair{0L, 64}, std::pair{64L, 37}}) {
                SCOPED_TRACE(testing::Message() << "class " << c.name << ", zone " << zone
                                                << ", heaters " << first << "+" << active);
                ++combinations;
                std::array<kernels::StepParams, N_CONDITIONS> params;
                for (int k = 0; k < N_CONDITIONS; ++k) {
                    const int month = CONDITIONS[k].month;
                    const double cold_c = in.cold_water_c[month - 1];
                    const double t0min =
                        t0min_c(small_p99(), c.capacity_l, cold_c, s.thermal().desired_temp_c);
                    const double setpoints[3] = {
                        s.thermal().base_setpoint_c, s.thermal().max_temp_c - delta,
                        std::min(t0min + delta, s.thermal().base_setpoint_c)};
                    params[k] = make_step_params(s, c, cold_c, in.ambient_c.at(zone)[month - 1],
                                                 setpoints[CONDITIONS[k].oc]);
                }

                const BlockId id{s.run().seed, subaggregate_type_id(zone, c.name), first, active};
                const kernels::PhiloxBatchFn ref_philox =
                    kernels::select_kernel("reference").philox_batch;
                kernels::HouseholdBlock hh, hh_kernel;
                ThermalBlock initial, initial_kernel;
                sample_households(s, id, ref_philox, hh, initial);
                // The kernel's own vectorised generator gives the same households.
                sample_households(s, id, tested.philox_batch, hh_kernel, initial_kernel);
                ASSERT_EQ(std::memcmp(hh.room_min_c, hh_kernel.room_min_c, sizeof hh.room_min_c),
                          0);
                ASSERT_EQ(std::memcmp(hh.room_max_c, hh_kernel.room_max_c, sizeof hh.room_max_c),
                          0);
                ASSERT_EQ(std::memcmp(hh.cooled, hh_kernel.cooled, sizeof hh.cooled), 0);
                ASSERT_EQ(hh.active_heaters, active);
                ASSERT_EQ(hh_kernel.active_heaters, active);
                ASSERT_EQ(first_difference(initial, initial_kernel, BLOCK_HEATERS), -1);
                FlowRows flows(model.max_duration_min()), flows_kernel(model.max_duration_min());
                const std::size_t row_floats =
                    std::size_t(MINUTES_PER_DAY + model.max_duration_min()) * BLOCK_HEATERS;
                // Reference (one condition per call), kernel (all conditions per call), each
                // minute by minute and a whole day per call (state kept in registers).
                std::array<ThermalBlock, N_CONDITIONS> ref, ker, ref_day, ker_day;
                ref.fill(initial);
                ker.fill(initial);
                ref_day.fill(initial);
                ker_day.fill(initial);
                using Counts = std::array<std::int32_t, MINUTES_PER_DAY>;
                for (int day = 0; day < DAYS; ++day) {
                    flows.add_day(model, id, std::uint32_t(day), ref_philox);
                    flows_kernel.add_day(model, id, std::uint32_t(day), tested.philox_batch);
                    ASSERT_EQ(
                        std::memcmp(flows.data(), flows_kernel.data(), row_floats * sizeof(float)),
                        0)
                        << "draws of day " << day << " differ with the kernel's generator";
                    auto measured = [&](int k) { return day == DAYS - 1 && k != UNMEASURED; };
                    std::array<Counts, N_CONDITIONS> n_ref{}, n_ker{}, d_ref{}, d_ker{};
                    auto conditions = [&](std::array<ThermalBlock, N_CONDITIONS>& states,
                                          std::array<Counts, N_CONDITIONS>& counts) {
                        std::array<kernels::BlockCondition, N_CONDITIONS> out;
                        for (int k = 0; k < N_CONDITIONS; ++k)
                            out[k] = {&params[k], &states[k],
                                      measured(k) ? counts[k].data() : nullptr};
                        return out;
                    };
                    const auto ref_minute = conditions(ref, n_ref),
                               ker_minute = conditions(ker, n_ker);
                    for (int m = 0; m < MINUTES_PER_DAY; ++m) {
                        const float on_before = ref[0].on[0];
                        for (const kernels::BlockCondition& one : ref_minute)
                            kernels::step_block_reference(hh, flows.data(), {m, m + 1}, &one, 1);
                        tested.step_block(hh, flows.data(), {m, m + 1}, ker_minute.data(),
                                          N_CONDITIONS);
                        switches += ref[0].on[0] != on_before;
                        for (int k = 0; k < N_CONDITIONS; ++k) {
                            const int lane = first_difference(ref[k], ker[k], active);
                            if (lane >= 0 || n_ref[k][m] != n_ker[k][m]) {
                                ADD_FAILURE()
                                    << tested.name << " differs from reference: month "
                                    << CONDITIONS[k].month << ", OC "
                                    << CONDITION_KINDS[std::size_t(CONDITIONS[k].oc)].name
                                    << ", day " << day << ", minute " << m << ", on_count "
                                    << n_ref[k][m] << " vs " << n_ker[k][m]
                                    << (lane >= 0 ? ", " + describe(ref[k], ker[k], lane)
                                                  : std::string());
                                return;
                            }
                        }
                    }
                    const auto ref_whole = conditions(ref_day, d_ref),
                               ker_whole = conditions(ker_day, d_ker);
                    for (const kernels::BlockCondition& one : ref_whole)
                        kernels::step_block_reference(hh, flows.data(), {0, MINUTES_PER_DAY}, &one,
                                                      1);
                    tested.step_block(hh, flows.data(), {0, MINUTES_PER_DAY}, ker_whole.data(),
                                      N_CONDITIONS);
                    for (int k = 0; k < N_CONDITIONS; ++k) {
                        const int a = first_difference(ref_day[k], ker_day[k], active);
                        const int b = first_difference(ref_day[k], ref[k], active);
                        ASSERT_EQ(a, -1) << "whole-day call, condition " << k << ", day " << day
                                         << ": " << describe(ref_day[k], ker_day[k], a);
                        ASSERT_EQ(b, -1) << "whole-day vs minute calls, condition " << k << ", day "
                                         << day << ": " << describe(ref_day[k], ref[k], b);
                        ASSERT_EQ(d_ref[k], d_ker[k]);
                        ASSERT_EQ(d_ref[k], n_ref[k]);
                    }
                    flows.next_day();
                    flows_kernel.next_day();
                }
                for (int k = 0; k < N_CONDITIONS; ++k)
                    for (int i = 0; i < active; ++i) {
                        episodes += long(ref[k].episodes[i]);
                        cold += long(ref[k].cold_episodes[i]);
                    }
            }
    // The data exercised what matters: thermostat switches and withdrawal episodes.
    EXPECT_EQ(combinations, 12);
    EXPECT_GT(switches, 100);
    EXPECT_GT(episodes, 1000);
    // ... and the cold branch of eq. (6): tanks at or below T* at an episode's start.
    EXPECT_GT(cold, 0) << "no cold episode: the undiluted-draw branch was not compared";
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelBitwise, test::every_kernel(), test::kernel_name);

}  // namespace
}  // namespace ewhflex
