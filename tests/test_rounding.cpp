// The float32 step against the same model in double (docs/model.md section 15): on real
// households and draws, the thermostat states and temperatures of the scalar reference (and
// so of every kernel, which are bit-identical to it) must follow a double-precision Euler
// integration of docs/model.md §2 written here independently of the kernel's arithmetic.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "block_inputs.hpp"
#include "kernel_table.hpp"
#include "kernels.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

// One heater of docs/model.md §2 in double.
struct DoubleHeater {
    double t_c;
    int q;
    double hot_fraction = 1.0;
    double previous_flow = 0.0;
};

struct Agreement {
    long heater_minutes = 0;
    long q_differs = 0;
    double abs_t_error_sum = 0.0;
    long on_float = 0, on_double = 0;
};

Agreement compare_with_double(const std::string& zone, const std::string& class_name, int month,
                              double setpoint_c, int blocks) {
    const Scenario& s = test::paper_scenario();
    const Inputs& in = test::paper_inputs();
    const EwhClass& c = test::class_named(in, class_name);
    const double cold_c = in.cold_water_c[std::size_t(month - 1)];
    const HourlyProfile& ambient = in.ambient_c.at(zone)[std::size_t(month - 1)];
    const DrawModel model(s, in.hot_water_share_percent);
    const kernels::StepParams p = make_step_params(s, c, cold_c, ambient, setpoint_c);
    const kernels::PhiloxBatchFn philox = kernels::select_kernel("reference").philox_batch;
    // eq. (1) in SI units (docs/model.md §1).
    const double heat_capacity =
        s.water().water_specific_heat * c.capacity_l * s.water().water_density;
    const double delta = s.thermal().half_band_c();

    Agreement a;
    for (int b = 0; b < blocks; ++b) {
        const BlockId id{s.run().seed, subaggregate_type_id(zone, c.name), long(b) * BLOCK_HEATERS,
                         BLOCK_HEATERS};
        kernels::HouseholdBlock hh;
        kernels::ThermalBlock st;
        sample_households(s, id, philox, hh, st);
        std::array<DoubleHeater, BLOCK_HEATERS> dbl;
        for (int i = 0; i < BLOCK_HEATERS; ++i)
            dbl[std::size_t(i)] = {setpoint_c + double(st.theta_c[i]), int(st.on[i])};
        FlowRows flows(model.max_duration_min());
        const int days = s.run().warmup_days + s.run().measured_days;
        for (int day = 0; day < days; ++day) {
            flows.add_day(model, id, std::uint32_t(day), philox);
            const bool measured = day >= s.run().warmup_days;
            std::array<std::int32_t, MINUTES_PER_DAY> on{};
            for (int m = 0; m < MINUTES_PER_DAY; ++m) {
                test::step_one(kernels::step_block_reference, p, hh, st, flows.data(), m, m + 1,
                               on.data());
                const double ambient_c = ambient[std::size_t(m / 60)];
                for (int i = 0; i < BLOCK_HEATERS; ++i) {
                    DoubleHeater& h = dbl[std::size_t(i)];
                    const double room_c = ambient_c < hh.room_min_c[i] ? hh.room_min_c[i]
                                          : ambient_c > hh.room_max_c[i] && hh.cooled[i] > 0.5f
                                              ? hh.room_max_c[i]
                                              : ambient_c;
                    const double flow = flows.data()[m * BLOCK_HEATERS + i];
                    if (flow > 0.0 && h.previous_flow == 0.0)
                        h.hot_fraction =
                            h.t_c > s.thermal().desired_temp_c
                                ? (s.thermal().desired_temp_c - cold_c) / (h.t_c - cold_c)
                                : 1.0;
                    const double hot_flow = flow > 0.0 ? h.hot_fraction * flow : 0.0;
                    const int q_during = h.q;
                    h.t_c += s.water().step_s *
                             (-(h.t_c - room_c) / (c.shell_resistance_c_per_w * heat_capacity) -
                              hot_flow / (60.0 * c.capacity_l) * (h.t_c - cold_c) +
                              q_during * c.power_w / heat_capacity);
                    if (h.t_c > setpoint_c + delta) h.q = 0;
                    if (h.t_c < setpoint_c - delta) h.q = 1;
                    h.previous_flow = flow;
                    if (measured) {
                        ++a.heater_minutes;
                        a.on_double += q_during;
                        a.abs_t_error_sum += std::abs(setpoint_c + double(st.theta_c[i]) - h.t_c);
                        a.q_differs += int(st.on[i]) != h.q;
                    }
                }
                if (measured) a.on_float += on[std::size_t(m)];
            }
            flows.next_day();
        }
    }
    return a;
}

// The free-running comparison measures the drift that docs/model.md section 15 reports. Its
// limits do not depend on which household happens to land on a threshold: one crossing moved
// by a minute desynchronises that heater for up to a heating cycle (~60 heater-minutes, 4e-5
// of the sample), and the limits allow about 25 of those while a wrong coefficient or a
// missing term moves every heater and fails them. The exact, luck-free check is the next test.
TEST(Rounding, FloatStepFollowsDoublePrecisionModel) {
    for (const double setpoint : {65.0, 72.5, 56.0}) {
        SCOPED_TRACE(testing::Message() << "set-point " << setpoint);
        const Agreement a = compare_with_double("B", "80l", 8, setpoint, 16);
        const double q_share = double(a.q_differs) / double(a.heater_minutes);
        const double mean_t_error = a.abs_t_error_sum / double(a.heater_minutes);
        const double duty_float = double(a.on_float) / double(a.heater_minutes);
        const double duty_double = double(a.on_double) / double(a.heater_minutes);
        std::printf(
            "set-point %.1f degC: q differs in %ld of %ld heater-minutes (%.1e), mean "
            "|T - T_double| %.1e K, duty %.6f float / %.6f double\n",
            setpoint, a.q_differs, a.heater_minutes, q_share, mean_t_error, duty_float,
            duty_double);
        EXPECT_LT(q_share, 1e-3);
        EXPECT_LT(mean_t_error, 5e-3);
        EXPECT_LT(std::abs(duty_float - duty_double), 1e-3);
    }
}

// Every heater-minute of real households and draws, the float step against one double Euler
// step from the same float state (re-synchronised every minute, so nothing accumulates): the
// temperature within the rounding bound of the operations involved, the thermostat state
// exactly unless the double temperature lies within that bound of a threshold, the episode's
// hot fraction at its start, and the minute's power count exactly the states held during it.
TEST(Rounding, EachMinuteIsOneDoubleStepFromTheFloatState) {
    const Scenario& s = test::paper_scenario();
    const Inputs& in = test::paper_inputs();
    const EwhClass& c = test::class_named(in, "80l");
    const int month = 2;
    const double cold_c = in.cold_water_c[std::size_t(month - 1)];
    const HourlyProfile& ambient = in.ambient_c.at("C")[std::size_t(month - 1)];
    const DrawModel model(s, in.hot_water_share_percent);
    const kernels::PhiloxBatchFn philox = kernels::select_kernel("reference").philox_batch;
    const double heat_capacity =
        s.water().water_specific_heat * c.capacity_l * s.water().water_density;
    const double delta = s.thermal().half_band_c();
    long checked = 0, near_threshold = 0, starts = 0, switches = 0;
    for (const double setpoint : {65.0, 56.0}) {
        const kernels::StepParams p = make_step_params(s, c, cold_c, ambient, setpoint);
        for (int b = 0; b < 4; ++b) {
            const BlockId id{s.run().seed, subaggregate_type_id("C", c.name),
                             long(b) * BLOCK_HEATERS, BLOCK_HEATERS};
            kernels::HouseholdBlock hh;
            kernels::ThermalBlock st;
            sample_households(s, id, philox, hh, st);
            FlowRows flows(model.max_duration_min());
            for (int day = 0; day < 2; ++day) {
                flows.add_day(model, id, std::uint32_t(day), philox);
                for (int m = 0; m < MINUTES_PER_DAY; ++m) {
                    const kernels::ThermalBlock before = st;
                    std::array<std::int32_t, MINUTES_PER_DAY> on{};
                    test::step_one(kernels::step_block_reference, p, hh, st, flows.data(), m, m + 1,
                                   on.data());
                    int on_before = 0;
                    const double ambient_c = ambient[std::size_t(m / 60)];
                    for (int i = 0; i < BLOCK_HEATERS; ++i) {
                        const auto where = [&] {
                            return testing::Message()
                                   << "set-point " << setpoint << ", block " << b << ", day " << day
                                   << ", minute " << m << ", heater " << i;
                        };
                        const double theta = before.theta_c[i];
                        const double t = setpoint + theta;
                        const int q = int(before.on[i]);
                        on_before += q;
                        const double flow = flows.data()[m * BLOCK_HEATERS + i];
                        const bool start = flow > 0.0 && before.was_drawing[i] == 0.0f;
                        const double f =
                            start ? (t > s.thermal().desired_temp_c
                                         ? (s.thermal().desired_temp_c - cold_c) / (t - cold_c)
                                         : 1.0)
                                  : double(before.hot_fraction[i]);
                        const double room_c = ambient_c < hh.room_min_c[i] ? hh.room_min_c[i]
                                              : ambient_c > hh.room_max_c[i] && hh.cooled[i] > 0.5f
                                                  ? hh.room_max_c[i]
                                                  : ambient_c;
                        const double k =
                            s.water().step_s / (c.shell_resistance_c_per_w * heat_capacity);
                        const double drain = s.water().step_s * f * flow / (60.0 * c.capacity_l);
                        const double heat = s.water().step_s * q * c.power_w / heat_capacity;
                        const double next = t - (t - room_c) * k - drain * (t - cold_c) + heat;
                        // 16 roundings of 2^-24 of the largest magnitudes on the step's paths
                        // (theta, the room term formed from T_sp - T_e, the drain, the heat).
                        const double bound =
                            16.0 * 0x1p-24 *
                            (std::abs(theta) + (std::abs(setpoint - room_c) + std::abs(theta)) * k +
                             drain * std::abs(t - cold_c) + heat);
                        const double want_theta = next - setpoint;
                        ++checked;
                        ASSERT_NEAR(st.theta_c[i], want_theta, bound) << where();
                        if (start) {
                            ++starts;
                            if (std::abs(t - s.thermal().desired_temp_c) > bound) {
                                ASSERT_NEAR(st.hot_fraction[i], f, 8.0 * 0x1p-24) << where();
                            }
                        }
                        if (std::abs(std::abs(want_theta) - delta) <= bound) {
                            ++near_threshold;
                            continue;
                        }
                        const int q_want = want_theta < -delta ? 1 : want_theta > delta ? 0 : q;
                        ASSERT_EQ(int(st.on[i]), q_want) << where();
                        switches += q_want != q;
                    }
                    ASSERT_EQ(on[std::size_t(m)], on_before) << "minute " << m;
                }
                flows.next_day();
            }
        }
    }
    std::printf(
        "%ld heater-minutes, %ld episode starts, %ld switches, %ld within rounding of a "
        "threshold\n",
        checked, starts, switches, near_threshold);
    EXPECT_GT(starts, 1000);
    EXPECT_GT(switches, 1000);
}

}  // namespace
}  // namespace ewhflex
