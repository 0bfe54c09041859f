// The room temperature rule of docs/model.md §3 (Sec. II.C), observed through the kernel:
// with no draw and the heater off, one minute changes theta by the shell loss only, so the
// room temperature T_e the kernel used can be read back from the change.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "block_inputs.hpp"
#include "kernel_table.hpp"
#include "kernels.hpp"
#include "model_run.hpp"
#include "random_streams.hpp"
#include "room_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

double float_ulp(double x) {
    return std::ldexp(1.0, std::ilogb(float(x)) - 23);
}

struct Lane {
    float room_min, room_max;
    bool cooled;
};

// Room thresholds of the lanes: T_e,min in [18,20], T_e,max in [24,26].
const Lane LANES[] = {
    {19.0f, 25.0f, false}, {19.0f, 25.0f, true}, {18.2f, 24.1f, true},
    {19.8f, 25.9f, false}, {19.8f, 25.9f, true}, {18.2f, 24.1f, false},
};
constexpr int N_LANES = 6;

// docs/model.md §3: T_e = T_e,min below it; T_e,max above it when cooled; else ambient.
double expected_room_c(const Lane& l, double ambient) {
    if (ambient < l.room_min) return l.room_min;
    if (ambient > l.room_max && l.cooled) return l.room_max;
    return ambient;
}

class RoomTemperature : public ::testing::Test {
  protected:
    void SetUp() override {
        const Inputs& in = test::paper_inputs();
        // Each hour's ambient value tests one branch for some of the lanes.
        ambient_ = {5.0,  30.0, 22.0, 19.5, 24.5, 18.0, 26.5, 19.0, 25.0, 21.0, 20.5, 23.5,
                    -3.0, 35.0, 19.9, 24.0, 22.2, 22.4, 22.6, 22.8, 23.0, 23.2, 23.4, 23.6};
        p_ = make_step_params(test::paper_scenario(), test::class_named(in, "80l"),
                              in.cold_water_c[7], ambient_, 65.0);
        for (int i = 0; i < BLOCK_HEATERS; ++i) {
            const Lane& l = LANES[i % N_LANES];
            hh_.room_min_c[i] = l.room_min;
            hh_.room_max_c[i] = l.room_max;
            hh_.cooled[i] = l.cooled ? 1.0f : 0.0f;
        }
        flows_.assign(std::size_t(MINUTES_PER_DAY + 16) * BLOCK_HEATERS, 0.0f);
    }

    kernels::ThermalBlock fresh() const {
        kernels::ThermalBlock st{};
        for (int i = 0; i < BLOCK_HEATERS; ++i) {
            st.theta_c[i] = THETA0;
            st.on[i] = 0.0f;
            st.hot_fraction[i] = 1.0f;
        }
        return st;
    }

    // T_e that explains the change of theta over one minute: theta' = theta - (T - T_e) a.
    double room_used_c(float theta_before, float theta_after) const {
        return double(p_.setpoint_c) + theta_before -
               (double(theta_before) - theta_after) / p_.loss_per_min;
    }
    // theta' carries at most one rounding of theta's magnitude and T_sp - T_e one of its own;
    // dividing by the loss coefficient scales the first.
    double tolerance_c(double room_c) const {
        return 2.0 * float_ulp(THETA0) / p_.loss_per_min + 2.0 * float_ulp(65.0 - room_c);
    }

    static constexpr float THETA0 = 0.5f;  // inside the band: the heater stays off
    HourlyProfile ambient_{};
    kernels::StepParams p_{};
    kernels::HouseholdBlock hh_{};
    std::vector<float, xsimd::aligned_allocator<float, 64>> flows_;
};

TEST_F(RoomTemperature, EveryBranchOfTheRuleThroughTheKernel) {
    int below = 0, above_cooled = 0, above_not_cooled = 0, between = 0;
    for (int hour = 0; hour < 24; ++hour) {
        kernels::ThermalBlock st = fresh();
        const int minute = 60 * hour + 17;
        test::step_one(kernels::step_block_reference, p_, hh_, st, flows_.data(), minute,
                       minute + 1, nullptr);
        for (int i = 0; i < BLOCK_HEATERS; ++i) {
            const Lane& l = LANES[i % N_LANES];
            const double a = ambient_[hour];
            const double expected = expected_room_c(l, a);
            if (a < l.room_min)
                ++below;
            else if (a > l.room_max)
                (l.cooled ? above_cooled : above_not_cooled)++;
            else
                ++between;
            ASSERT_EQ(st.on[i], 0.0f);
            EXPECT_NEAR(room_used_c(THETA0, st.theta_c[i]), expected, tolerance_c(expected))
                << "hour " << hour << ", ambient " << a << ", lane " << i << " (T_e,min "
                << l.room_min << ", T_e,max " << l.room_max << ", cooled " << l.cooled << ")";
        }
    }
    // Every branch was exercised.
    EXPECT_GT(below, 0);
    EXPECT_GT(above_cooled, 0);
    EXPECT_GT(above_not_cooled, 0);
    EXPECT_GT(between, 0);
}

TEST_F(RoomTemperature, TheRoomChangesAtTheHourBoundaryWithinOneCall) {
    // Minutes 119 and 120 straddle hours 1 (30 degC) and 2 (22 degC).
    kernels::ThermalBlock one_call = fresh();
    test::step_one(kernels::step_block_reference, p_, hh_, one_call, flows_.data(), 119, 121,
                   nullptr);
    kernels::ThermalBlock two_calls = fresh();
    test::step_one(kernels::step_block_reference, p_, hh_, two_calls, flows_.data(), 119, 120,
                   nullptr);
    kernels::ThermalBlock after_119 = two_calls;
    test::step_one(kernels::step_block_reference, p_, hh_, two_calls, flows_.data(), 120, 121,
                   nullptr);
    for (int i = 0; i < BLOCK_HEATERS; ++i) {
        EXPECT_EQ(std::bit_cast<std::uint32_t>(one_call.theta_c[i]),
                  std::bit_cast<std::uint32_t>(two_calls.theta_c[i]))
            << "lane " << i;
        const Lane& l = LANES[i % N_LANES];
        const double r1 = expected_room_c(l, 30.0), r2 = expected_room_c(l, 22.0);
        EXPECT_NEAR(room_used_c(THETA0, after_119.theta_c[i]), r1, tolerance_c(r1));
        // Second minute starts from a theta a bit below THETA0; same error scale.
        const double used = double(p_.setpoint_c) + after_119.theta_c[i] -
                            (double(after_119.theta_c[i]) - two_calls.theta_c[i]) / p_.loss_per_min;
        EXPECT_NEAR(used, r2, tolerance_c(r2));
    }
}

TEST(RoomTemperatureInputs, SampledHouseholdsFollowSection3) {
    const Scenario& s = test::paper_scenario();
    constexpr int BLOCKS = 200;
    const double n = double(BLOCKS) * BLOCK_HEATERS;
    double sum_min = 0, sum_max = 0, cooled = 0, on = 0;
    kernels::HouseholdBlock hh;
    kernels::ThermalBlock st;
    for (int b = 0; b < BLOCKS; ++b) {
        sample_households(s,
                          {s.run().seed, subaggregate_type_id("B", "80l"), long(b) * BLOCK_HEATERS,
                           BLOCK_HEATERS},
                          kernels::select_kernel("reference").philox_batch, hh, st);
        for (int i = 0; i < BLOCK_HEATERS; ++i) {
            ASSERT_GE(hh.room_min_c[i], 18.0f);
            ASSERT_LE(hh.room_min_c[i], 20.0f);
            ASSERT_GE(hh.room_max_c[i], 24.0f);
            ASSERT_LE(hh.room_max_c[i], 26.0f);
            ASSERT_TRUE(hh.cooled[i] == 0.0f || hh.cooled[i] == 1.0f);
            ASSERT_GE(st.theta_c[i], -2.5f);  // T ~ U[T_sp - Delta, T_sp + Delta]
            ASSERT_LE(st.theta_c[i], 2.5f);
            ASSERT_TRUE(st.on[i] == 0.0f || st.on[i] == 1.0f);
            ASSERT_EQ(st.episodes[i], 0.0f);
            sum_min += hh.room_min_c[i];
            sum_max += hh.room_max_c[i];
            cooled += hh.cooled[i];
            on += st.on[i];
        }
    }
    // Means of U[a, a+2] (sd 2/sqrt(12)) and Bernoulli shares, within 5 standard errors.
    const double se_uniform = 2.0 / std::sqrt(12.0) / std::sqrt(n);
    EXPECT_NEAR(sum_min / n, 19.0, 5 * se_uniform);
    EXPECT_NEAR(sum_max / n, 25.0, 5 * se_uniform);
    const double pc = s.room().cooled_share;
    EXPECT_NEAR(cooled / n, pc, 5 * std::sqrt(pc * (1 - pc) / n));
    EXPECT_NEAR(on / n, 0.5, 5 * std::sqrt(0.25 / n));
}

}  // namespace
}  // namespace ewhflex
