// The templated minute step of docs/model.md §2, through the scalar reference kernel, on
// hand-built blocks of the 80 l class: explicit Euler of eq. (1) against a double-precision
// hand computation, the mixing rule (6), episodes, the thermostat (2) and the power count.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "kernels.hpp"
#include "model_run.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

// docs/model.md §1, written out here rather than taken from the engine.
constexpr double STEP_S = 60.0;
constexpr double SW = 4186.0;  // J/(kg degC)
constexpr double RHO = 1.0;    // kg/l
constexpr double V_L = 80.0;
constexpr double P_W = 1200.0;
constexpr double R_C_PER_W = 45.0 / (1.35 * 1000.0 / 24.0);  // Table I, 80 l: 0.8000
constexpr double T_DESIRED = 40.0;
constexpr double T_SP = 65.0;
constexpr double DELTA = 2.5;
constexpr double ROOM_C = 22.0;  // between T_e,min and T_e,max: T_e = ambient

// eq. (1), explicit Euler over one minute, in double.
double euler_c(double t_c, double room_c, double cold_c, double hot_flow_lpm, int q) {
    return t_c +
           STEP_S * (-(t_c - room_c) / (R_C_PER_W * SW * V_L * RHO) -
                     hot_flow_lpm / (60.0 * V_L) * (t_c - cold_c) + q * P_W / (SW * V_L * RHO));
}

// Error bound of the float step: every term of eq. (1) is a product of a few float-rounded
// factors (each off by at most 2^-24 relative) and the sums round once more, so the result
// is within a few units of 2^-24 times the sum of the magnitudes involved. 16 units covers
// the at most ~8 roundings on any path with a factor of two to spare.
double step_tolerance(double theta_c, double t_c, double room_c, double cold_c, double hot_flow_lpm,
                      int q) {
    const double loss = STEP_S * std::abs(t_c - room_c) / (R_C_PER_W * SW * V_L * RHO);
    const double drain = STEP_S * hot_flow_lpm / (60.0 * V_L) * std::abs(t_c - cold_c);
    const double heat = STEP_S * q * P_W / (SW * V_L * RHO);
    return 16.0 * 0x1p-24 * (std::abs(theta_c) + loss + drain + heat);
}

struct Bench {
    kernels::StepParams p{};
    kernels::HouseholdBlock hh{};
    kernels::ThermalBlock st{};
    std::vector<float, xsimd::aligned_allocator<float, 64>> flows;
    std::vector<std::int32_t> on_count;
    double cold_c = 0.0;

    Bench()
        : flows(std::size_t(MINUTES_PER_DAY + 16) * BLOCK_HEATERS, 0.0f),
          on_count(MINUTES_PER_DAY, 0) {
        const Scenario& s = test::paper_scenario();
        const Inputs& in = test::paper_inputs();
        cold_c = in.cold_water_c[1];  // February
        HourlyProfile ambient{};
        ambient.fill(ROOM_C);
        p = make_step_params(s, test::class_named(in, "80l"), cold_c, ambient, T_SP);
        for (int i = 0; i < BLOCK_HEATERS; ++i) {
            hh.room_min_c[i] = 19.0f;
            hh.room_max_c[i] = 25.0f;
            hh.cooled[i] = 0.0f;
            st.theta_c[i] = 0.0f;
            st.on[i] = 0.0f;
            st.hot_fraction[i] = 1.0f;
            st.was_drawing[i] = 0.0f;
            st.episodes[i] = 0.0f;
            st.cold_episodes[i] = 0.0f;
        }
        hh.active_heaters = BLOCK_HEATERS;
    }

    void set_flow(int minute, int lane, float flow_lpm) {
        flows[std::size_t(minute) * BLOCK_HEATERS + std::size_t(lane)] = flow_lpm;
    }
    void step(int begin, int end, bool measured = true) {
        test::step_one(kernels::step_block_reference, p, hh, st, flows.data(), begin, end,
                       measured ? on_count.data() : nullptr);
    }
};

TEST(MinuteStep, StepParamsAreTheCoefficientsOfEquation1) {
    Bench b;
    EXPECT_FLOAT_EQ(b.p.loss_per_min, float(STEP_S / (R_C_PER_W * SW * V_L * RHO)));
    EXPECT_FLOAT_EQ(b.p.draw_per_lpm, float(STEP_S / (60.0 * V_L)));
    EXPECT_FLOAT_EQ(b.p.heat_c_per_min, float(STEP_S * P_W / (SW * V_L * RHO)));
    EXPECT_EQ(b.p.half_band_c, float(DELTA));
    EXPECT_EQ(b.p.setpoint_c, float(T_SP));
    EXPECT_FLOAT_EQ(b.p.cold_offset_c, float(T_SP - b.cold_c));
    EXPECT_FLOAT_EQ(b.p.desired_offset_c, float(T_DESIRED - T_SP));
    EXPECT_FLOAT_EQ(b.p.desired_minus_cold_c, float(T_DESIRED - b.cold_c));
}

TEST(MinuteStep, NoDrawMatchesExplicitEuler) {
    Bench b;
    const float thetas[] = {-2.4f, -1.0f, -0.3f, 0.0f, 0.7f, 1.9f, 2.2f, -2.49f};
    int lane = 0;
    for (float theta : thetas)
        for (int q = 0; q < 2; ++q, ++lane) {
            b.st.theta_c[lane] = theta;
            b.st.on[lane] = float(q);
        }
    const kernels::ThermalBlock before = b.st;
    const int minute = 600;
    b.step(minute, minute + 1);
    for (int i = 0; i < lane; ++i) {
        SCOPED_TRACE(testing::Message()
                     << "lane " << i << ", theta " << before.theta_c[i] << ", q " << before.on[i]);
        const int q = int(before.on[i]);
        const double t = T_SP + double(before.theta_c[i]);
        const double expected = euler_c(t, ROOM_C, b.cold_c, 0.0, q) - T_SP;
        EXPECT_NEAR(b.st.theta_c[i], expected,
                    step_tolerance(before.theta_c[i], t, ROOM_C, b.cold_c, 0.0, q));
        // Thermostat on the new temperature (none of these lands near a threshold).
        const int q_new = expected > DELTA ? 0 : (expected < -DELTA ? 1 : q);
        EXPECT_EQ(b.st.on[i], float(q_new));
        EXPECT_EQ(b.st.was_drawing[i], 0.0f);
        EXPECT_EQ(b.st.episodes[i], 0.0f);
    }
    // The heater loses heat with q = 0 and gains it with q = 1 at this temperature.
    EXPECT_LT(b.st.theta_c[6], before.theta_c[6]);
    EXPECT_GT(b.st.theta_c[7], before.theta_c[7]);
}

TEST(MinuteStep, EpisodeStartSetsHotFractionAndHotFlow) {
    Bench b;
    const float flows[] = {4.0f, 6.5f, 8.0f, 12.0f, 15.75f};
    const float thetas[] = {0.0f, -2.5f, 2.5f, 1.25f, -1.75f};
    const int minute = 7 * 60 + 13;
    for (int i = 0; i < 5; ++i) {
        b.st.theta_c[i] = thetas[i];
        b.st.on[i] = float(i % 2);
        b.set_flow(minute, i, flows[i]);
    }
    const kernels::ThermalBlock before = b.st;
    b.step(minute, minute + 1);
    for (int i = 0; i < 5; ++i) {
        SCOPED_TRACE(testing::Message() << "lane " << i);
        const double t = T_SP + double(thetas[i]);
        const double f = (T_DESIRED - b.cold_c) / (t - b.cold_c);  // eq. (6)
        EXPECT_NEAR(b.st.hot_fraction[i], f, 8.0 * 0x1p-24 * f);
        const int q = int(before.on[i]);
        const double hot = f * flows[i];
        const double expected = euler_c(t, ROOM_C, b.cold_c, hot, q) - T_SP;
        EXPECT_NEAR(b.st.theta_c[i], expected,
                    step_tolerance(thetas[i], t, ROOM_C, b.cold_c, hot, q));
        EXPECT_EQ(b.st.was_drawing[i], 1.0f);
        EXPECT_EQ(b.st.episodes[i], 1.0f);
        EXPECT_EQ(b.st.cold_episodes[i], 0.0f);
    }
    // Lanes without a draw start no episode.
    EXPECT_EQ(b.st.episodes[5], 0.0f);
    EXPECT_EQ(b.st.hot_fraction[5], 1.0f);
}

TEST(MinuteStep, TankAtOrBelowDesiredTemperatureGivesUndilutedWaterAndAColdEpisode) {
    for (const bool measured : {true, false}) {
        SCOPED_TRACE(measured ? "measured minute" : "warm-up minute");
        Bench b;
        const float at_desired = float(T_DESIRED - T_SP);  // T = T* exactly: -25
        ASSERT_EQ(double(at_desired), T_DESIRED - T_SP);
        const float thetas[] = {at_desired, at_desired - 5.0f, std::nextafter(at_desired, 0.0f),
                                at_desired + 1.0f};
        const bool cold[] = {true, true, false, false};
        const int minute = 19 * 60;
        for (int i = 0; i < 4; ++i) {
            b.st.theta_c[i] = thetas[i];
            b.set_flow(minute, i, 9.0f);
        }
        b.step(minute, minute + 1, measured);
        for (int i = 0; i < 4; ++i) {
            SCOPED_TRACE(testing::Message()
                         << "lane " << i << ", T - T* = " << double(thetas[i]) + T_SP - T_DESIRED);
            const double t = T_SP + double(thetas[i]);
            const double f = cold[i] ? 1.0 : (T_DESIRED - b.cold_c) / (t - b.cold_c);
            if (cold[i])
                EXPECT_EQ(b.st.hot_fraction[i], 1.0f);
            else
                EXPECT_NEAR(b.st.hot_fraction[i], f, 8.0 * 0x1p-24);
            EXPECT_LE(b.st.hot_fraction[i], 1.0f);
            const double hot = f * 9.0;
            // The step is 'heater off' here: the thermostat was 0 before the minute.
            EXPECT_NEAR(b.st.theta_c[i], euler_c(t, ROOM_C, b.cold_c, hot, 0) - T_SP,
                        step_tolerance(thetas[i], t, ROOM_C, b.cold_c, hot, 0));
            // Episodes are counted in measured minutes only (BlockCondition::on_count set).
            EXPECT_EQ(b.st.episodes[i], measured ? 1.0f : 0.0f);
            EXPECT_EQ(b.st.cold_episodes[i], measured && cold[i] ? 1.0f : 0.0f);
        }
        // A tank this cold turns the heater on.
        EXPECT_EQ(b.st.on[0], 1.0f);
    }
}

TEST(MinuteStep, HotFractionIsHeldForTheWholeEpisode) {
    // One episode over minutes 100..103 (overlapping draws add: 8, 8+4, 12, 4), a gap at 104,
    // a new episode at 105..106. Stepped minute by minute in `a`, in one call in `b`.
    Bench a, b;
    const float flow[] = {8.0f, 12.0f, 12.0f, 4.0f, 0.0f, 6.0f, 6.0f, 0.0f};
    for (int k = 0; k < 8; ++k) {
        a.set_flow(100 + k, 0, flow[k]);
        b.set_flow(100 + k, 0, flow[k]);
    }
    a.st.theta_c[0] = b.st.theta_c[0] = 1.5f;
    float f_first = 0.0f, f_second = 0.0f;
    for (int k = 0; k < 8; ++k) {
        SCOPED_TRACE(testing::Message() << "minute " << 100 + k);
        const kernels::ThermalBlock before = a.st;
        a.step(100 + k, 101 + k);
        const double t = T_SP + double(before.theta_c[0]);
        if (k == 0 || k == 5) {
            EXPECT_NEAR(a.st.hot_fraction[0], (T_DESIRED - a.cold_c) / (t - a.cold_c),
                        8.0 * 0x1p-24);
            (k == 0 ? f_first : f_second) = a.st.hot_fraction[0];
        } else {
            // Same bits: f is not recomputed from the (now cooler) tank.
            EXPECT_EQ(a.st.hot_fraction[0], before.hot_fraction[0]);
        }
        const double hot = double(a.st.hot_fraction[0]) * flow[k];
        const int q = int(before.on[0]);
        EXPECT_NEAR(a.st.theta_c[0], euler_c(t, ROOM_C, a.cold_c, hot, q) - T_SP,
                    step_tolerance(before.theta_c[0], t, ROOM_C, a.cold_c, hot, q));
    }
    EXPECT_EQ(a.st.episodes[0], 2.0f);
    // The second episode starts from a cooler tank, so its mix takes more hot water.
    EXPECT_GT(f_second, f_first);
    // One call over the same minutes (state kept in registers) gives the same bits.
    b.step(100, 108);
    EXPECT_EQ(std::bit_cast<std::uint32_t>(b.st.theta_c[0]),
              std::bit_cast<std::uint32_t>(a.st.theta_c[0]));
    EXPECT_EQ(b.st.on[0], a.st.on[0]);
    EXPECT_EQ(std::bit_cast<std::uint32_t>(b.st.hot_fraction[0]),
              std::bit_cast<std::uint32_t>(a.st.hot_fraction[0]));
    EXPECT_EQ(b.st.episodes[0], 2.0f);
    EXPECT_EQ(a.on_count, b.on_count);
}

TEST(MinuteStep, EpisodeRunningAcrossCallsIsNotRestarted) {
    Bench b;
    b.st.theta_c[0] = 0.5f;
    b.set_flow(10, 0, 8.0f);
    b.set_flow(11, 0, 8.0f);
    b.step(10, 11);
    const float f = b.st.hot_fraction[0];
    b.step(11, 12);
    EXPECT_EQ(b.st.hot_fraction[0], f);
    EXPECT_EQ(b.st.episodes[0], 1.0f);
}

// Thermostat (2) isolated: no loss, no draw, no heating, so the step leaves theta exactly.
TEST(MinuteStep, ThermostatAtAndAroundBothThresholds) {
    Bench b;
    b.p.loss_per_min = 0.0f;
    b.p.heat_c_per_min = 0.0f;
    const float d = float(DELTA);
    const float up = std::numeric_limits<float>::infinity();
    struct Case {
        float theta;
        int q_before, q_after;
    };
    const Case cases[] = {
        {d, 1, 1},                      // exactly +Delta: not above, stays on
        {d, 0, 0},                      // exactly +Delta, off: stays off
        {std::nextafter(d, up), 1, 0},  // just above +Delta: turns off
        {std::nextafter(d, up), 0, 0},
        {-d, 0, 0},                       // exactly -Delta: not below, keeps off
        {-d, 1, 1},                       // exactly -Delta: keeps on
        {std::nextafter(-d, -up), 0, 1},  // just below -Delta: turns on
        {std::nextafter(-d, -up), 1, 1},
        {0.0f, 0, 0},  // inside the band: keeps its state
        {0.0f, 1, 1},
        {std::nextafter(d, 0.0f), 1, 1},
        {std::nextafter(-d, 0.0f), 0, 0},
    };
    int on_before = 0;
    int n = 0;
    for (const Case& c : cases) {
        b.st.theta_c[n] = c.theta;
        b.st.on[n] = float(c.q_before);
        on_before += c.q_before;
        ++n;
    }
    for (int i = n; i < BLOCK_HEATERS; ++i) b.st.theta_c[i] = 0.0f;
    b.step(0, 1);
    for (int i = 0; i < n; ++i) {
        SCOPED_TRACE(testing::Message()
                     << "theta " << cases[i].theta << " q " << cases[i].q_before);
        EXPECT_EQ(b.st.theta_c[i], cases[i].theta);
        EXPECT_EQ(b.st.on[i], float(cases[i].q_after));
    }
    EXPECT_EQ(b.on_count[0], on_before);
}

TEST(MinuteStep, ThermostatActsOnTheUpdatedTemperatureAndPowerIsTheStateBefore) {
    Bench b;
    // Lane 0: on near the top: the minute's heating takes it above +Delta, so it turns off,
    // but it was on during the minute. Lane 1: off near the bottom: the minute's loss takes it
    // below -Delta; it turns on and counts from the next minute.
    b.st.theta_c[0] = 2.4f;
    b.st.on[0] = 1.0f;
    b.st.theta_c[1] = -2.4995f;
    b.st.on[1] = 0.0f;
    for (int i = 2; i < BLOCK_HEATERS; ++i) b.st.theta_c[i] = 0.0f;
    const double t1 = T_SP - 2.4995;
    ASSERT_LT(euler_c(t1, ROOM_C, b.cold_c, 0.0, 0) - T_SP, -DELTA - 1e-4);
    ASSERT_GT(euler_c(T_SP + 2.4, ROOM_C, b.cold_c, 0.0, 1) - T_SP, DELTA + 1e-2);
    b.step(300, 301);
    EXPECT_EQ(b.st.on[0], 0.0f);
    EXPECT_EQ(b.st.on[1], 1.0f);
    EXPECT_EQ(b.on_count[300], 1);  // lane 0's q before the update
    b.step(301, 302);
    EXPECT_EQ(b.on_count[301], 1);  // now lane 1
    // A third minute, stepped: lane 1 keeps heating inside the band, lane 0 stays off.
    ASSERT_EQ(b.st.on[0], 0.0f);
    ASSERT_EQ(b.st.on[1], 1.0f);
    b.step(302, 303);
    EXPECT_EQ(b.on_count[302], 1);
    EXPECT_EQ(b.on_count[303], 0) << "a minute not stepped is not counted";
}

TEST(MinuteStep, OnCountAddsToWhatIsThereAndWarmupCountsNothing) {
    Bench b;
    for (int i = 0; i < 10; ++i) b.st.on[i] = 1.0f;
    for (int i = 10; i < BLOCK_HEATERS; ++i) b.st.on[i] = 0.0f;
    b.on_count[50] = 1000;
    b.step(50, 51);
    EXPECT_EQ(b.on_count[50], 1010);
    b.step(51, 52, /*measured=*/false);
    EXPECT_EQ(b.on_count[51], 0);
}

TEST(MinuteStep, PartialBlockCountsOnlyActiveLanes) {
    Bench b;
    b.hh.active_heaters = 37;
    for (int i = 0; i < BLOCK_HEATERS; ++i) {
        b.st.on[i] = 1.0f;
        b.st.theta_c[i] = -1.0f;
        b.set_flow(0, i, 8.0f);
    }
    const kernels::ThermalBlock before = b.st;
    b.step(0, 2);
    EXPECT_EQ(b.on_count[0], 37);
    EXPECT_EQ(b.on_count[1], 37);
    for (int i = 0; i < 37; ++i) {
        EXPECT_NE(b.st.theta_c[i], before.theta_c[i]) << "active lane " << i << " not stepped";
        EXPECT_EQ(b.st.episodes[i], 1.0f);
    }
    // The reference kernel leaves the padding lanes alone (minute_step.hpp, step_block).
    for (int i = 37; i < BLOCK_HEATERS; ++i) {
        EXPECT_EQ(b.st.theta_c[i], before.theta_c[i]) << "padding lane " << i;
        EXPECT_EQ(b.st.episodes[i], 0.0f) << "padding lane " << i;
    }
}

}  // namespace
}  // namespace ewhflex
