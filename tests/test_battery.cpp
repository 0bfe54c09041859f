// The virtual battery of docs/model.md §22: its tallies against brute-force counts over a
// small fleet's base states minute by minute, its identification (the SPEC's and the refined
// one) against sums formed by hand, its flat-bid prediction against hand-solved cases, and the
// energy identity dx/dt = u - alpha x of the controlled fleet.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "area_profiles.hpp"
#include "battery.hpp"
#include "battery_identification.hpp"
#include "battery_tables.hpp"
#include "condition_kinds.hpp"
#include "condition_tallies.hpp"
#include "dispatch_run.hpp"
#include "dispatch_table.hpp"
#include "interval.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"
#include "type_simulation.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::HOURS_PER_DAY;
using kernels::MINUTES_PER_DAY;

const kernels::Kernel& reference_kernel() {
    return kernels::select_kernel("reference");
}

// Sicily in August, 200 heaters a type (three full blocks and one of 8), three replicas.
Scenario small_sicily() {
    Scenario s = test::small_paper_scenario(200, 2000, {8});
    s.run().areas = {"Sicily"};
    s.run().replicas = 3;
    return s;
}

// The battery counts of every type, formed from the type fleets' base states (type_fleet.hpp,
// a path of its own) at the start of every minute of the measured day: for the full sample,
// and for each replica (replica + 1).
struct BruteForce {
    std::vector<std::vector<BatteryTally>> tallies;  // [type][0: full, r + 1: replica r]
};

BruteForce brute_force(const Scenario& s, const Inputs& in, const ModelRun& run,
                       std::size_t month = 0) {
    const DrawModel draws(s, in.hot_water_share_percent);
    const DispatchContext c{
        s, in, run.types, run.nominal_mw, run.set_points, draws, reference_kernel(), nullptr, {}};
    MonthFleets m = month_fleets(c, month, 0);
    BruteForce out;
    const int replicas = replicas_used(s.run());
    for (std::size_t t = 0; t < run.types.size(); ++t) {
        const SwitchLimits limits =
            switch_limits(s, run.set_points.at(run.types[t].ewh_class, month));
        std::vector<BatteryTally> tallies(std::size_t(replicas) + 1);
        TypeFleet& fleet = m.fleets[t];
        for (int minute = 0; minute < MINUTES_PER_DAY; ++minute) {
            fleet.advance_to(minute, reference_kernel());
            for (const FleetBlock& b : fleet.blocks()) {
                double room = 0.0, above = 0.0;  // the block's sums, in lane order
                std::array<std::int64_t, BATTERY_LADDER_STEPS> room_capped{}, above_capped{};
                for (int lane = 0; lane < b.households.active_heaters; ++lane) {
                    const float theta = b.state.theta_c[lane];
                    const bool on = b.state.on[lane] == 1.0f;
                    for (BatteryTally* tally :
                         {&tallies[0], &tallies[std::size_t(b.replica) + 1]}) {
                        tally->chargeable[minute] += theta < limits.theta_max;
                        tally->sheddable[minute] += on && theta <= limits.theta_lo;
                    }
                    room += std::max(0.0f, limits.theta_max - theta);
                    above += std::max(0.0f, theta - limits.theta_lo);
                    // Each heater's margins in whole micro-kelvin, capped at 1, 2, ..., 32 K.
                    const std::int64_t r =
                        std::llround(std::max(0.0f, limits.theta_max - theta) * 1e6);
                    const std::int64_t a =
                        std::llround(std::max(0.0f, theta - limits.theta_lo) * 1e6);
                    for (int j = 0; j < BATTERY_LADDER_STEPS; ++j) {
                        const std::int64_t cap = (j + 1) * std::int64_t(1000000);
                        room_capped[j] += std::min(cap, r);
                        above_capped[j] += std::min(cap, a);
                    }
                }
                if (minute % 60 != 0) continue;
                for (BatteryTally* tally : {&tallies[0], &tallies[std::size_t(b.replica) + 1]}) {
                    const int h = minute / 60;
                    tally->room_below_max[h] += std::llround(room * 1e6);
                    tally->heat_above_lo[h] += std::llround(above * 1e6);
                    for (int j = 0; j < BATTERY_LADDER_STEPS; ++j) {
                        tally->room_capped[h][j] += room_capped[j];
                        tally->above_capped[h][j] += above_capped[j];
                    }
                }
            }
        }
        out.tallies.push_back(std::move(tallies));
    }
    return out;
}

void expect_same(const BatteryTally& a, const BatteryTally& b) {
    EXPECT_EQ(a.chargeable, b.chargeable);
    EXPECT_EQ(a.sheddable, b.sheddable);
    EXPECT_EQ(a.room_below_max, b.room_below_max);
    EXPECT_EQ(a.heat_above_lo, b.heat_above_lo);
    EXPECT_EQ(a.room_capped, b.room_capped);
    EXPECT_EQ(a.above_capped, b.above_capped);
}

TEST(BatteryTally, CountsEveryMinutesBaseStatesOfTheFullSampleAndOfEachReplica) {
    const Scenario s = small_sicily();
    const Inputs in = load_inputs(s);
    const ModelRun run = run_model(s, in, reference_kernel());
    const BruteForce brute = brute_force(s, in, run);
    ASSERT_EQ(brute.tallies.size(), run.types.size());
    for (std::size_t t = 0; t < run.types.size(); ++t) {
        SCOPED_TRACE(testing::Message() << "type " << t);
        expect_same(run.tallies.battery(t, 0), brute.tallies[t][0]);
        const TypeTallies alone = simulate_type(
            s, in, run.types[t], run.set_points, {}, DrawModel(s, in.hot_water_share_percent),
            reference_kernel(), {0, heater_blocks(s.run())}, nullptr);
        ASSERT_EQ(alone.replicas.size(), 3u);
        for (std::size_t r = 0; r < alone.replicas.size(); ++r) {
            SCOPED_TRACE(testing::Message() << "replica " << r);
            expect_same(alone.replicas[r].battery(0, 0), brute.tallies[t][r + 1]);
        }
        // Not vacuous: some heaters may be switched each way, some heat is stored.
        const BatteryTally& b = brute.tallies[t][0];
        EXPECT_GT(*std::max_element(b.chargeable.begin(), b.chargeable.end()), 0);
        EXPECT_GT(*std::max_element(b.heat_above_lo.begin(), b.heat_above_lo.end()), 0);
        // Some margins lie between the caps: the capped sums grow, then stop at the full sum
        // (to the rounding: each heater's margin in whole micro-kelvin, the full sum a block's).
        for (int h = 0; h < HOURS_PER_DAY; ++h) {
            EXPECT_LT(b.above_capped[h][0], b.above_capped[h][BATTERY_LADDER_STEPS - 1]);
            EXPECT_LE(b.above_capped[h][BATTERY_LADDER_STEPS - 1],
                      b.heat_above_lo[h] + s.run().heaters);
        }
    }
}

TEST(BatteryTally, EventsInTheRunDoNotChangeTheBatteryCounts) {
    const Scenario plain = small_sicily();
    const Scenario with = test::with_events(plain, 17 * 60 + 30, 60, 120);
    const ModelRun a = run_model(plain, load_inputs(plain), reference_kernel());
    const ModelRun b = run_model(with, load_inputs(with), reference_kernel());
    for (std::size_t t = 0; t < a.types.size(); ++t)
        expect_same(a.tallies.battery(t, 0), b.tallies.battery(t, 0));
}

// The switching limits are T_max and the comfort limit T_0^min (not T_0^min + delta, the
// min-OC set-point), both relative to the base set-point, which the states are relative to.
TEST(BatteryTally, SwitchLimitsAreTmaxAndT0minAboveTheBaseSetPoint) {
    Scenario s = small_sicily();
    SetPoints sp{};
    sp.t0min_c = 47.25;
    sp.min_unclamped_c = sp.t0min_c + s.thermal().half_band_c();
    sp.base_c = 55.5;
    sp.max_c = s.thermal().max_temp_c - s.thermal().half_band_c();
    const SwitchLimits l = switch_limits(s, sp);
    EXPECT_FLOAT_EQ(l.theta_max, float(s.thermal().max_temp_c - 55.5));
    EXPECT_FLOAT_EQ(l.theta_lo, float(47.25 - 55.5));
}

// At the base set-point's upper bound (T_max - delta) a heater's last heating minute takes it
// past T_max: the room below T_max is a positive part, not a difference (heaters above T_max
// have no room, they do not take any away).
TEST(BatteryTally, HeatersAboveTmaxHaveNoRoomBelowIt) {
    Scenario s = small_sicily();
    s.thermal().base_setpoint_c = s.thermal().max_temp_c - s.thermal().half_band_c();
    const Inputs in = load_inputs(s);
    const ModelRun run = run_model(s, in, reference_kernel());
    const BruteForce brute = brute_force(s, in, run);
    for (std::size_t t = 0; t < run.types.size(); ++t) {
        SCOPED_TRACE(testing::Message() << "type " << t);
        expect_same(run.tallies.battery(t, 0), brute.tallies[t][0]);
    }
}

// Two months: each month's tallies are its own base's, and each month's intervals are the
// spread of its own replicas' batteries (identified again here from simulate_type's replica
// tallies), not another month's.
TEST(BatteryTally, EachMonthCountsItsOwnBaseAndHasItsOwnReplicasIntervals) {
    Scenario s = small_sicily();
    s.run().months = {1, 8};
    const Inputs in = load_inputs(s);
    const ModelRun run = run_model(s, in, reference_kernel());
    const int replicas = replicas_used(s.run());
    ASSERT_EQ(replicas, 3);
    std::vector<ConditionTallies> replica_tallies(std::size_t(replicas),
                                                  ConditionTallies(run.types.size(), 2));
    for (std::size_t t = 0; t < run.types.size(); ++t) {
        const TypeTallies alone = simulate_type(
            s, in, run.types[t], run.set_points, {}, DrawModel(s, in.hot_water_share_percent),
            reference_kernel(), {0, heater_blocks(s.run())}, nullptr);
        for (int r = 0; r < replicas; ++r)
            replica_tallies[std::size_t(r)].set_type(t, alone.replicas[std::size_t(r)]);
    }
    const std::vector<long> n = replica_heaters(s.run().heaters, replicas);
    std::vector<AreaProfiles> profiles;
    for (int r = 0; r < replicas; ++r)
        profiles.emplace_back(run.nominal_mw, replica_tallies[std::size_t(r)],
                              double(n[std::size_t(r)]) * s.run().measured_days);
    const Interval interval(replicas);
    ASSERT_EQ(run.batteries.size(), 2u);
    for (std::size_t mi = 0; mi < 2; ++mi) {
        SCOPED_TRACE(testing::Message() << "month " << s.run().months[mi]);
        const BruteForce brute = brute_force(s, in, run, mi);
        for (std::size_t t = 0; t < run.types.size(); ++t)
            expect_same(run.tallies.battery(t, mi), brute.tallies[t][0]);
        std::vector<Battery> parts, refined_parts;
        for (int r = 0; r < replicas; ++r) {
            const HeaterSample replica{replica_tallies[std::size_t(r)], profiles[std::size_t(r)],
                                       double(n[std::size_t(r)]) * s.run().measured_days};
            parts.push_back(identify_battery(s, in, run.types, run.nominal_mw, replica, 0, mi));
            refined_parts.push_back(
                refine_battery(s, in, run.types, run.nominal_mw, replica, 0, mi, parts.back()));
        }
        const AreaBattery& b = run.batteries[mi];
        for (int h : {0, 7, 18}) {
            std::vector<double> e_up, u_down, refined_e_down, refined_u_up;
            for (std::size_t r = 0; r < parts.size(); ++r) {
                e_up.push_back(parts[r].hours[std::size_t(h)].e_up_mwh);
                u_down.push_back(parts[r].hours[std::size_t(h)].u_down_mw);
                refined_e_down.push_back(refined_parts[r].hours[std::size_t(h)].e_down_mwh);
                refined_u_up.push_back(refined_parts[r].hours[std::size_t(h)].u_up_mw);
            }
            // The refined battery's intervals from the replicas' refined batteries.
            const BatteryHour& rv = b.refined.hours[std::size_t(h)];
            EXPECT_NEAR(b.refined_hi.hours[std::size_t(h)].e_down_mwh - rv.e_down_mwh,
                        interval.half_width(refined_e_down), 1e-9 * rv.e_down_mwh);
            EXPECT_NEAR(rv.u_up_mw - b.refined_lo.hours[std::size_t(h)].u_up_mw,
                        interval.half_width(refined_u_up), 1e-9 * std::max(1.0, rv.u_up_mw));
            const BatteryHour& v = b.value.hours[std::size_t(h)];
            EXPECT_NEAR(b.hi.hours[std::size_t(h)].e_up_mwh - v.e_up_mwh, interval.half_width(e_up),
                        1e-9 * v.e_up_mwh);
            EXPECT_NEAR(v.u_down_mw - b.lo.hours[std::size_t(h)].u_down_mw,
                        interval.half_width(u_down), 1e-9 * std::max(1.0, v.u_down_mw));
        }
    }
}

// The sum of two tables is the sum of their battery counts, and every count of the battery
// is visited once by for_each_count (the order that packs the tallies for the ranks' sum).
TEST(BatteryTally, TablesAddAndVisitEveryBatteryCount) {
    ConditionTallies a(2, 3), b(2, 3);
    std::int64_t next = 1;
    a.for_each_count([&](std::int64_t& v) { v = next++; });
    b.for_each_count([&](std::int64_t& v) { v = 1000000 + next++; });
    const std::int64_t counted = next - 1;
    const std::int64_t per_battery =
        2 * MINUTES_PER_DAY + 2 * HOURS_PER_DAY + 2 * HOURS_PER_DAY * BATTERY_LADDER_STEPS;
    EXPECT_EQ(counted, 2 * (6 * per_battery + 6 * OPERATING_CONDITIONS * (MINUTES_PER_DAY + 2)));
    ConditionTallies sum = a;
    sum.add(b);
    for (std::size_t t = 0; t < 2; ++t)
        for (std::size_t m = 0; m < 3; ++m) {
            const BatteryTally &x = a.battery(t, m), &y = b.battery(t, m), &z = sum.battery(t, m);
            for (int i : {0, 719, MINUTES_PER_DAY - 1}) {
                EXPECT_EQ(z.chargeable[i], x.chargeable[i] + y.chargeable[i]);
                EXPECT_EQ(z.sheddable[i], x.sheddable[i] + y.sheddable[i]);
            }
            for (int h : {0, 11, HOURS_PER_DAY - 1}) {
                EXPECT_EQ(z.room_below_max[h], x.room_below_max[h] + y.room_below_max[h]);
                EXPECT_EQ(z.heat_above_lo[h], x.heat_above_lo[h] + y.heat_above_lo[h]);
                EXPECT_GT(x.heat_above_lo[h], 0);  // visited, so set
                for (int j : {0, BATTERY_LADDER_STEPS - 1}) {
                    EXPECT_EQ(z.room_capped[h][j], x.room_capped[h][j] + y.room_capped[h][j]);
                    EXPECT_EQ(z.above_capped[h][j], x.above_capped[h][j] + y.above_capped[h][j]);
                    EXPECT_GT(x.above_capped[h][j], 0);
                }
            }
        }
}

TEST(BatteryIdentification, HourlyFiguresAreTheStatesSumsInMwAndMwh) {
    const Scenario s = small_sicily();
    const Inputs in = load_inputs(s);
    const ModelRun run = run_model(s, in, reference_kernel());
    const BruteForce brute = brute_force(s, in, run);
    ASSERT_EQ(run.batteries.size(), 1u);
    const Battery& b = run.batteries[0].value;
    const AreaProfiles steady(run.nominal_mw, run.tallies,
                              double(s.run().heaters) * s.run().measured_days);
    const std::span<const double> base = steady(0, 0, BASE);
    const double n = double(s.run().heaters);
    double conductance = 0.0, capacity = 0.0;
    for (std::size_t t = 0; t < run.types.size(); ++t) {
        const EwhClass& c = in.classes[run.types[t].ewh_class];
        const double real = run.nominal_mw(0, Eigen::Index(t)) / (c.power_w * 1e-6);
        conductance += real / c.shell_resistance_c_per_w;
        capacity += real * s.water().water_density * c.capacity_l * s.water().water_specific_heat;
    }
    EXPECT_NEAR(b.alpha_per_h, 3600.0 * conductance / capacity, 1e-12);
    EXPECT_GT(b.alpha_per_h, 0.005);  // a day's standing loss is a few per cent of the heat
    for (int h = 0; h < HOURS_PER_DAY; ++h) {
        SCOPED_TRACE(testing::Message() << "hour " << h);
        double up = INFINITY, down = INFINITY, mean = 0.0, e_up = 0.0, e_down = 0.0;
        for (int m = h * 60; m < h * 60 + 60; ++m) {
            double charge = 0.0, shed = 0.0;
            for (std::size_t t = 0; t < run.types.size(); ++t) {
                const double mw = run.nominal_mw(0, Eigen::Index(t)) / n;
                charge += mw * double(brute.tallies[t][0].chargeable[m]);
                shed += mw * double(brute.tallies[t][0].sheddable[m]);
            }
            up = std::min(up, charge - base[std::size_t(m)]);
            down = std::min(down, base[std::size_t(m)] - shed);
            mean += base[std::size_t(m)] / 60.0;
        }
        for (std::size_t t = 0; t < run.types.size(); ++t) {
            const EwhClass& c = in.classes[run.types[t].ewh_class];
            const double real_per_heater =
                run.nominal_mw(0, Eigen::Index(t)) / (c.power_w * 1e-6) / n;
            const double mwh_per_k = real_per_heater * s.water().water_density * c.capacity_l *
                                     s.water().water_specific_heat / 3.6e9;
            e_up += mwh_per_k * double(brute.tallies[t][0].room_below_max[h]) * 1e-6;
            e_down += mwh_per_k * double(brute.tallies[t][0].heat_above_lo[h]) * 1e-6;
        }
        const BatteryHour& got = b.hours[std::size_t(h)];
        EXPECT_NEAR(got.p_base_mw, mean, 1e-9 * std::max(1.0, mean));
        EXPECT_NEAR(got.u_up_mw, up, 1e-9 * std::max(1.0, up));
        EXPECT_NEAR(got.u_down_mw, down, 1e-9 * std::max(1.0, std::abs(down)));
        EXPECT_NEAR(got.e_up_mwh, e_up, 1e-9 * e_up);
        EXPECT_NEAR(got.e_down_mwh, e_down, 1e-9 * e_down);
        EXPECT_GT(got.e_up_mwh, 0.0);
        EXPECT_GT(got.u_up_mw, 0.0);
        // The intervals hold the figures and have a width with three replicas.
        const BatteryHour& lo = run.batteries[0].lo.hours[std::size_t(h)];
        const BatteryHour& hi = run.batteries[0].hi.hours[std::size_t(h)];
        for (auto f : {&BatteryHour::p_base_mw, &BatteryHour::u_up_mw, &BatteryHour::u_down_mw,
                       &BatteryHour::e_up_mwh, &BatteryHour::e_down_mwh}) {
            EXPECT_LE(lo.*f, got.*f);
            EXPECT_GE(hi.*f, got.*f);
            EXPECT_NEAR(got.*f - lo.*f, hi.*f - got.*f, 1e-9 * std::max(1.0, std::abs(got.*f)));
        }
        EXPECT_LT(lo.e_up_mwh, hi.e_up_mwh);
    }
}

// The refined battery of a run: within the SPEC battery (the hour it holds is part of what the
// states allow), with intervals that hold it, and its bids never above the SPEC's.
TEST(BatteryIdentification, TheRefinedBatteryLiesWithinTheSpecBattery) {
    const Scenario s = small_sicily();
    const ModelRun run = run_model(s, load_inputs(s), reference_kernel());
    ASSERT_EQ(run.batteries.size(), 1u);
    const AreaBattery& b = run.batteries[0];
    EXPECT_EQ(b.refined.alpha_per_h, b.value.alpha_per_h);
    int tighter = 0;
    for (std::size_t h = 0; h < std::size_t(HOURS_PER_DAY); ++h) {
        SCOPED_TRACE(testing::Message() << "hour " << h);
        const BatteryHour &spec = b.value.hours[h], &refined = b.refined.hours[h];
        EXPECT_EQ(refined.p_base_mw, spec.p_base_mw);
        EXPECT_LE(refined.u_up_mw, spec.u_up_mw);
        EXPECT_LE(refined.u_down_mw, spec.u_down_mw);
        // To the rounding of the sums (a heater's margin, a block's sum, to micro-kelvin).
        EXPECT_LE(refined.e_up_mwh, spec.e_up_mwh * (1.0 + 1e-8));
        EXPECT_LE(refined.e_down_mwh, spec.e_down_mwh * (1.0 + 1e-8));
        EXPECT_GT(refined.u_up_mw, 0.0);
        EXPECT_GT(refined.e_down_mwh, 0.0);
        tighter += refined.u_up_mw < spec.u_up_mw;
        for (auto f : {&BatteryHour::u_up_mw, &BatteryHour::u_down_mw, &BatteryHour::e_up_mwh,
                       &BatteryHour::e_down_mwh}) {
            EXPECT_LE(b.refined_lo.hours[h].*f, refined.*f);
            EXPECT_GE(b.refined_hi.hours[h].*f, refined.*f);
        }
        EXPECT_LT(b.refined_lo.hours[h].e_down_mwh, b.refined_hi.hours[h].e_down_mwh);
        for (int sign : {+1, -1})
            for (int window : {60, 240})
                EXPECT_LE(battery_flat_bid(b.refined, sign, int(h) * 60, window),
                          battery_flat_bid(b.value, sign, int(h) * 60, window) * (1.0 + 1e-8));
    }
    EXPECT_GT(tighter, 0);  // tanks that fill within the hour limit the up power
}

// The refined battery by hand: one type of four heaters with whole-kelvin margins (so that the
// ladder's lines between caps are exact), on a quarter of every minute; the other types have
// none. Each heater holds min(margin, (1 - duty) rise d) up and min(margin, duty rise d) down.
// The hand case: four heaters of the first type with whole-kelvin margins at every hour's
// start (room below T_max 2, 2, 20, 20 K, heat above T_lo 1, 1, 10, 10 K), the base's
// on-counts left to the test, and a SPEC battery that never binds.
struct HandCase {
    Scenario s = small_sicily();
    Inputs in = load_inputs(s);
    ModelRun run = run_model(s, in, reference_kernel());
    ConditionTallies hand{run.types.size(), 1};
    std::array<double, 4> room{2, 2, 20, 20}, above{1, 1, 10, 10};
    Battery spec;
    double rise = 0.0, mwh_per_k = 0.0;  // K/h at full power; MWh per K of one sample heater

    HandCase() {
        BatteryTally& tally = hand.battery(0, 0);
        for (int h = 0; h < HOURS_PER_DAY; ++h)
            for (int j = 0; j < BATTERY_LADDER_STEPS; ++j)
                for (std::size_t i = 0; i < room.size(); ++i) {
                    tally.room_capped[h][j] += std::llround(std::min(room[i], j + 1.0) * 1e6);
                    tally.above_capped[h][j] += std::llround(std::min(above[i], j + 1.0) * 1e6);
                }
        for (BatteryHour& h : spec.hours) h = {0.0, 1e9, 1e9, 1e9, 1e9};
        spec.alpha_per_h = 0.02;
        const EwhClass& c = in.classes[run.types[0].ewh_class];
        const double capacity =
            s.water().water_density * c.capacity_l * s.water().water_specific_heat;  // J/K
        rise = c.power_w * 3600.0 / capacity;
        mwh_per_k = run.nominal_mw(0, 0) / (c.power_w * 1e-6) / 4.0 * capacity / 3.6e9;
    }
    // The refined battery of the four heaters, with the base on-counts as set in `hand`.
    Battery refined() const {
        const AreaProfiles profiles(run.nominal_mw, hand, 4.0);
        return refine_battery(s, in, run.types, run.nominal_mw, {hand, profiles, 4.0}, 0, 0, spec);
    }
    // The heaters' sum of min(margin, kelvin), in MWh.
    double held(const std::array<double, 4>& margins, double kelvin) const {
        double sum = 0.0;
        for (double m : margins) sum += std::min(m, kelvin);
        return mwh_per_k * sum;
    }
};

TEST(BatteryIdentification, RefinedLimitsAndFlatBidSolvedByHand) {
    HandCase hc;
    const Scenario& s = hc.s;
    const Inputs& in = hc.in;
    const ModelRun& run = hc.run;
    const std::array<double, 4>&room = hc.room, &above = hc.above;
    const double rise = hc.rise;
    const auto held = [&hc](const std::array<double, 4>& m, double k) { return hc.held(m, k); };
    Battery& spec = hc.spec;
    hc.hand(0, 0, BASE).on.fill(1);  // of 4 samples: duty 1/4
    const AreaProfiles profiles(run.nominal_mw, hc.hand, 4.0);
    const HeaterSample sample{hc.hand, profiles, 4.0};
    const Battery b = hc.refined();
    const double u_up = held(room, 0.75 * rise), u_down = held(above, 0.25 * rise);
    const double e_up = held(room, 3.0 * rise), e_down = held(above, 1.0 * rise);
    ASSERT_GT(0.75 * rise, 2.0);  // the hand case has heaters that fill and heaters that do not
    ASSERT_LT(0.75 * rise, 20.0);
    for (const BatteryHour& h : b.hours) {
        EXPECT_NEAR(h.u_up_mw, u_up, 1e-9 * u_up);
        EXPECT_NEAR(h.u_down_mw, u_down, 1e-9 * u_down);
        EXPECT_NEAR(h.e_up_mwh, e_up, 1e-9 * e_up);
        EXPECT_NEAR(h.e_down_mwh, e_down, 1e-9 * e_down);
    }
    EXPECT_EQ(b.alpha_per_h, 0.02);
    // The flat bid: the power held for the hour, or the four hours' energy against the leakage.
    auto stored = [](double hours) { return -std::expm1(-0.02 * hours) / 0.02; };
    EXPECT_NEAR(battery_flat_bid(b, +1, 0, 60), std::min(u_up, e_up / stored(1.0)), 1e-9);
    EXPECT_NEAR(battery_flat_bid(b, +1, 0, 240), std::min(u_up, e_up / stored(4.0)), 1e-9);
    EXPECT_NEAR(battery_flat_bid(b, -1, 0, 240), std::min(u_down, e_down / stored(4.0)), 1e-9);
    // A power limit of the SPEC battery below the refined one's still binds.
    spec.hours[0].u_up_mw = 0.5 * u_up;
    EXPECT_EQ(refine_battery(s, in, run.types, run.nominal_mw, sample, 0, 0, spec).hours[0].u_up_mw,
              0.5 * u_up);
}

// Each hour's duty is that of its own window from its start, and a window past midnight takes
// the day's first hours: the base has all four heaters on in hour 0 only.
TEST(BatteryIdentification, RefinedDutyIsEachWindowsOwnAndWrapsPastMidnight) {
    HandCase hc;
    auto& on = hc.hand(0, 0, BASE).on;
    std::fill(on.begin(), on.end(), 0);
    std::fill(on.begin(), on.begin() + 60, 4);
    const Battery b = hc.refined();
    const double rise = hc.rise;
    // Hour 0: duty 1, nothing to give up, a full hour's heat to save.
    EXPECT_NEAR(b.hours[0].u_up_mw, 0.0, 1e-12);
    EXPECT_NEAR(b.hours[0].u_down_mw, hc.held(hc.above, rise), 1e-9);
    // Hour 1: duty 0 over the next hour and over the next four (hours 1-4).
    EXPECT_NEAR(b.hours[1].u_up_mw, hc.held(hc.room, rise), 1e-9);
    EXPECT_NEAR(b.hours[1].u_down_mw, 0.0, 1e-12);
    EXPECT_NEAR(b.hours[1].e_down_mwh, 0.0, 1e-12);
    // Hour 21: the four hours 21, 22, 23 and 0 of the repeated day: duty 1/4.
    EXPECT_NEAR(b.hours[21].e_down_mwh, hc.held(hc.above, rise), 1e-9);
    EXPECT_NEAR(b.hours[21].e_up_mwh, hc.held(hc.room, 3.0 * rise), 1e-9);
    EXPECT_NEAR(b.hours[20].e_down_mwh, 0.0, 1e-12);  // hours 20-23: duty 0
}

// A battery whose every hour is the same.
Battery flat_battery(double u_up, double u_down, double e_up, double e_down, double alpha) {
    Battery b;
    for (BatteryHour& h : b.hours) h = {0.0, u_up, u_down, e_up, e_down};
    b.alpha_per_h = alpha;
    return b;
}

TEST(BatteryFlatBid, EnergyBoundBidOfAnHourSolvedByHand) {
    // b (1 - e^{-0.1}) / 0.1 = 5 MWh after the hour: b = 0.5 / (1 - e^{-0.1}).
    const Battery b = flat_battery(10.0, 3.0, 5.0, 50.0, 0.1);
    EXPECT_NEAR(battery_flat_bid(b, +1, 120, 60), 0.5 / (1.0 - std::exp(-0.1)), 1e-12);
    // Down: the power limit binds (3 MW; 50 MWh would allow far more).
    EXPECT_DOUBLE_EQ(battery_flat_bid(b, -1, 120, 60), 3.0);
    // Two hours: the energy after 120 minutes binds.
    EXPECT_NEAR(battery_flat_bid(b, +1, 120, 120), 0.5 / (1.0 - std::exp(-0.2)), 1e-12);
    // Without leakage the stored energy is b D.
    EXPECT_NEAR(battery_flat_bid(flat_battery(10.0, 3.0, 5.0, 50.0, 0.0), +1, 0, 30), 10.0, 1e-12);
    EXPECT_NEAR(battery_flat_bid(flat_battery(20.0, 3.0, 5.0, 50.0, 0.0), +1, 0, 30), 10.0, 1e-12);
}

TEST(BatteryFlatBid, EveryHourTheWindowTouchesCountsAndTheDayRepeatsPastMidnight) {
    Battery b = flat_battery(10.0, 10.0, 1e6, 1e6, 0.01);
    b.hours[3].u_up_mw = 4.0;
    b.hours[0].u_down_mw = 2.0;
    // [02:00, 03:00) does not touch hour 3; [02:01, 03:01) does, by one minute.
    EXPECT_DOUBLE_EQ(battery_flat_bid(b, +1, 120, 60), 10.0);
    EXPECT_DOUBLE_EQ(battery_flat_bid(b, +1, 121, 60), 4.0);
    EXPECT_DOUBLE_EQ(battery_flat_bid(b, +1, 180, 1), 4.0);
    // 23:30 for an hour runs into hour 0 of the (repeated) day.
    EXPECT_DOUBLE_EQ(battery_flat_bid(b, -1, 23 * 60 + 30, 60), 2.0);
    EXPECT_DOUBLE_EQ(battery_flat_bid(b, -1, 23 * 60, 60), 10.0);
    // The energy at the window's last minute is that of the hour that holds it: a window
    // ending at 04:00 is judged by hour 4's energy too.
    b.hours[4].e_up_mwh = 1.0;
    EXPECT_NEAR(battery_flat_bid(b, +1, 200, 40), 1.0 * 0.01 / -std::expm1(-0.01 * 40.0 / 60.0),
                1e-9);
    EXPECT_DOUBLE_EQ(battery_flat_bid(b, +1, 200, 39), 4.0);
}

TEST(BatteryFlatBid, NeverNegative) {
    EXPECT_EQ(battery_flat_bid(flat_battery(-1.0, 5.0, 1.0, 1.0, 0.01), +1, 0, 60), 0.0);
    EXPECT_EQ(battery_flat_bid(flat_battery(5.0, 5.0, 1.0, -1.0, 0.01), -1, 0, 60), 0.0);
}

// Two areas and two months: each battery is that of its area and month, in the order of the
// table, and each dispatch's prediction and check row take its own.
TEST(BatteryPrediction, EachDispatchTakesTheBatteryOfItsAreaAndMonth) {
    Scenario s = test::small_paper_scenario(128, 500, {2, 8});
    s.run().areas = {"Sicily", "Italy"};
    s.run().replicas = 3;
    s.dispatch().present = true;
    s.dispatch().dispatch_directions = {"up", "down"};
    s.dispatch().dispatch_start_min = {1080};
    s.dispatch().dispatch_windows_min = {60};
    s.dispatch().dispatch_horizon_min = 30;
    const ModelRun r = run_model(s, load_inputs(s), reference_kernel());
    ASSERT_EQ(r.batteries.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(r.batteries[i].area, i / 2);
        EXPECT_EQ(r.batteries[i].month, s.run().months[i % 2]);
    }
    // The months and the areas differ, so a battery taken from the wrong one shows.
    EXPECT_NE(r.batteries[0].value.hours[18].u_up_mw, r.batteries[1].value.hours[18].u_up_mw);
    EXPECT_GT(r.batteries[2].value.hours[18].u_up_mw, 3.0 * r.batteries[0].value.hours[18].u_up_mw);
    ASSERT_EQ(r.dispatches.size(), 8u);
    for (const DispatchResult& d : r.dispatches) {
        const AreaBattery& own = battery_of(r.batteries, d.area, d.month);
        const int sign = direction_kind(d.spec.direction).sign;
        EXPECT_EQ(d.battery_mw,
                  battery_flat_bid(own.value, sign, d.spec.start_min, d.spec.window_min));
        EXPECT_EQ(d.battery_refined_mw,
                  battery_flat_bid(own.refined, sign, d.spec.start_min, d.spec.window_min));
        EXPECT_GT(d.battery_mw, 0.0);
        EXPECT_GT(d.battery_refined_mw, 0.0);
        for (const AreaBattery& other : r.batteries) {
            if (other.area == d.area && other.month == d.month) continue;
            EXPECT_NE(d.battery_mw,
                      battery_flat_bid(other.value, sign, d.spec.start_min, d.spec.window_min));
        }
    }
    // battery_check.csv: a row per area, month and direction, each of its one dispatch.
    std::istringstream rows(battery_check_rows(s, r));
    std::string line;
    std::size_t n = 0;
    for (; std::getline(rows, line); ++n) {
        ASSERT_LT(n, r.dispatches.size());
        const DispatchResult& d = r.dispatches[n];  // ordered alike: area, month, direction
        std::istringstream cells(line);
        std::vector<std::string> c;
        for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
        ASSERT_EQ(c.size(), 14u) << line;
        EXPECT_EQ(c[0], s.run().areas[d.area]);
        EXPECT_EQ(c[1], std::to_string(d.month));
        EXPECT_EQ(c[2], direction_kind(d.spec.direction).name);
        EXPECT_EQ(c[4], "1");
        EXPECT_NEAR(test::csv_number(c[6]), d.battery_mw / d.firm_mw, 5e-7) << line;
        EXPECT_NEAR(test::csv_number(c[10]), d.battery_refined_mw / d.firm_mw, 5e-7) << line;
    }
    EXPECT_EQ(n, r.dispatches.size());
}

// battery_check.csv's figures by hand: a firm MW of zero has no ratio (but counts as a
// dispatch), and an over-promise is a bid above the firm MW's lower bound, or above the firm
// MW itself where a single replica gives no bound (NaN).
TEST(BatteryCheck, ZeroFirmMwHasNoRatioAndOverPromisesAreJudgedAgainstTheLowerBound) {
    Scenario s = small_sicily();
    ModelRun r;
    auto dispatch = [](double firm, double firm_lo, double battery, double refined) {
        DispatchResult d{};
        d.area = 0;
        d.month = 8;
        d.spec = {Direction::Up, 1080, 60, 30};
        d.firm_mw = firm;
        d.firm_lo_mw = firm_lo;
        d.battery_mw = battery;
        d.battery_refined_mw = refined;
        return d;
    };
    // SPEC: no ratio, not over; ratio 0.9, over the lower bound only; ratio 1.25, over the
    // firm MW (no bound). Refined: not over; ratio 0.5, not over; ratio 1, not over.
    r.dispatches = {dispatch(0.0, 0.0, 0.0, 0.0), dispatch(2.0, 1.5, 1.8, 1.0),
                    dispatch(4.0, NAN, 5.0, 4.0)};
    EXPECT_EQ(battery_check_rows(s, r),
              "Sicily,8,up,60,3,2,1.075000,0.900000,1.250000,0.666667,0.750000,0.500000,"
              "1.000000,0.000000\n");
}

// The controlled fleet's heat above base, x(t) = sum of C (T_dispatch - T_base), follows
// dx/dt = u - alpha x, u = P_dispatch - P_base, minute by minute (docs/model.md §22): the
// shell loss is linear in T and a draw takes the same mixed energy from a hotter tank.
TEST(BatteryEnergyIdentity, TheControlledFleetsHeatFollowsTheBatteryEquation) {
    const Scenario s = small_sicily();
    const Inputs in = load_inputs(s);
    const ModelRun run = run_model(s, in, reference_kernel());
    const DrawModel draws(s, in.hot_water_share_percent);
    const DispatchContext c{
        s, in, run.types, run.nominal_mw, run.set_points, draws, reference_kernel(), nullptr, {}};
    MonthFleets m = month_fleets(c, 0, 0);
    const int start = 3 * 60;
    for (TypeFleet& f : m.fleets) f.advance_to(start, reference_kernel());
    const ControlledFleet fleet = area_fleet(c, m, 0, 0, -1, s.run().heaters);
    const double alpha = run.batteries[0].value.alpha_per_h;
    const double bid = 0.5 * battery_flat_bid(run.batteries[0].value, +1, start, 30);
    ASSERT_GT(bid, 0.0);
    double x = 0.0;  // the battery's own state, stepped minute by minute
    double worst = 0.0, largest = 0.0;
    for (int length = 1; length <= 30; ++length) {
        const std::vector<double> zero(std::size_t(length), 0.0);
        const std::vector<double> base =
            run_pass(fleet, {+1, 0, length, -1.0, zero}, {CandidateTrace::base()}, false,
                     reference_kernel())[0]
                .power_mw;
        const PassPlan plan{+1, length, length, -1.0, base};
        const std::vector<CandidateTrace> t =
            run_pass(fleet, plan, {CandidateTrace::base(), CandidateTrace::at(bid)}, false,
                     reference_kernel());
        const double u = t[1].power_mw.back() - t[0].power_mw.back();
        x = x * std::exp(-alpha / 60.0) + u / 60.0;
        const double simulated = t[1].heat_mwh - t[0].heat_mwh;
        worst = std::max(worst, std::abs(simulated - x));
        largest = std::max(largest, std::abs(x));
    }
    EXPECT_GT(largest, bid * 0.4);  // half an hour at the bid stores about bid / 2 MWh
    EXPECT_LT(worst, 1e-4 * largest) << "largest x " << largest << " MWh";
}

}  // namespace
}  // namespace ewhflex
