// The priority controller and the dispatches of docs/model.md §20: against a brute-force
// controller that sorts the whole fleet every minute and switches one heater at a time, a bid
// of 0 against the base, holding monotone in the bid, the power limit, the rebound cap, and
// the same bits for every kernel and thread count.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <utility>

#include "activation_table.hpp"
#include "bid_search.hpp"
#include "condition_kinds.hpp"
#include "dispatch_run.hpp"
#include "dispatch_table.hpp"
#include "model_run.hpp"
#include "product_results.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

const kernels::Kernel& reference_kernel() {
    for (const kernels::Kernel& k : kernels::kernel_table())
        if (std::string_view(k.name) == "reference") return k;
    throw std::logic_error("no reference kernel");
}

// A small Sicily in August (every zone and class of the area), its model run without
// dispatches, and the fleets of its measured day at a start.
struct SmallFleet {
    explicit SmallFleet(long heaters, int start, const kernels::Kernel& kernel = reference_kernel())
        : SmallFleet(scenario(heaters), start, kernel) {}
    // The fleets of another scenario of the same area and month (its run's dispatches too).
    SmallFleet(Scenario from, int start, const kernels::Kernel& kernel)
        : s(std::move(from)),
          in(load_inputs(s)),
          run(run_model(s, in, kernel)),
          draws(s, in.hot_water_share_percent),
          context{s, in, run.types, run.nominal_mw, run.set_points, draws, kernel, nullptr, {}},
          month(month_fleets(context, 0, 0)) {
        for (TypeFleet& f : month.fleets) f.advance_to(start, kernel);
        fleet = area_fleet(context, month, 0, 0, -1, s.run().heaters);
    }
    static Scenario scenario(long heaters) {
        Scenario s = test::small_paper_scenario(heaters, 2000, {8});
        s.run().areas = {"Sicily"};
        s.run().replicas = 3;
        return s;
    }
    // The base's power from the start on, by the controller's own expression.
    std::vector<double> base(int length, const kernels::Kernel& kernel) const {
        const std::vector<double> zero(std::size_t(length), 0.0);
        const PassPlan plan{+1, 0, length, -1.0, zero};
        return run_pass(fleet, plan, {CandidateTrace::base()}, false, kernel)[0].power_mw;
    }

    Scenario s;
    Inputs in;
    ModelRun run;
    DrawModel draws;
    DispatchContext context;
    MonthFleets month;
    ControlledFleet fleet;
};

// The power limit of the direction at the start's minute (a bid of 0 stepped one minute).
double first_minute_limit(const SmallFleet& fleet, int sign, int window,
                          const std::vector<double>& base) {
    const PassPlan first{sign, window, 1, -1.0, base};
    return run_pass(fleet.fleet, first, {CandidateTrace::at(0.0)}, false, reference_kernel())[0]
        .limit_mw[0];
}

// docs/model.md §20 as written: every minute the whole fleet sorted by priority, heaters
// switched one at a time while the rule says so, then every block stepped one minute.
std::vector<double> brute_force(const ControlledFleet& f, const PassPlan& plan, double bid,
                                double& heat_mwh) {
    struct Heater {
        std::size_t type, block;
        int lane;
        long index;
    };
    std::vector<const FleetBlock*> blocks;
    std::vector<std::size_t> block_type;
    std::vector<kernels::ThermalBlock> state;
    for (std::size_t k = 0; k < f.types.size(); ++k)
        for (const FleetBlock& b : f.types[k].fleet->blocks()) {
            blocks.push_back(&b);
            block_type.push_back(k);
            state.push_back(b.state);
        }
    const int start = f.types.front().fleet->cursor();
    std::vector<float> rows(std::size_t(MINUTES_PER_DAY) * BLOCK_HEATERS + 64, 0.0f);
    float* aligned = reinterpret_cast<float*>((reinterpret_cast<std::uintptr_t>(rows.data()) + 63) &
                                              ~std::uintptr_t(63));
    std::vector<std::int32_t> on_scratch(MINUTES_PER_DAY, 0);
    std::vector<double> power;
    for (int t = 0; t < plan.length; ++t) {
        std::vector<std::int64_t> on(f.types.size(), 0);
        std::vector<Heater> all;
        for (std::size_t b = 0; b < blocks.size(); ++b)
            for (int i = 0; i < blocks[b]->households.active_heaters; ++i) {
                on[block_type[b]] += state[b].on[i] > 0.5f;
                all.push_back({block_type[b], b, i, blocks[b]->first_heater + i});
            }
        const double base = plan.base_mw[std::size_t(t)];
        const bool window = t < plan.window;
        const double threshold = window ? bid : -plan.rebound_cap * bid;
        auto gap = [&] { return plan.sign * (fleet_power_mw(f, on) - base) - threshold; };
        auto theta = [&](const Heater& h) { return state[h.block].theta_c[h.lane]; };
        auto switch_in_order = [&](int action, bool deficit) {
            std::vector<Heater> order;
            for (const Heater& h : all) {
                const bool is_on = state[h.block].on[h.lane] > 0.5f;
                const FleetType& ft = f.types[h.type];
                if (action > 0 ? !is_on && theta(h) < ft.theta_max
                               : is_on && theta(h) > ft.theta_lo)
                    order.push_back(h);
            }
            std::sort(order.begin(), order.end(), [&](const Heater& a, const Heater& b) {
                if (theta(a) != theta(b))
                    return action > 0 ? theta(a) < theta(b) : theta(a) > theta(b);
                if (a.type != b.type) return a.type < b.type;
                return a.index < b.index;
            });
            for (const Heater& h : order) {
                if (deficit && gap() >= 0.0) break;
                on[h.type] += action;
                if (!deficit && gap() < 0.0) {
                    on[h.type] -= action;
                    break;
                }
                state[h.block].on[h.lane] = action > 0 ? 1.0f : 0.0f;
            }
        };
        if (window || plan.rebound_cap >= 0.0) {
            if (gap() < 0.0)
                switch_in_order(plan.sign, true);
            else if (gap() > 0.0 && window)
                switch_in_order(-plan.sign, false);
        }
        power.push_back(fleet_power_mw(f, on));
        const int m = start + t, offset = m >= MINUTES_PER_DAY ? MINUTES_PER_DAY : 0;
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            float* row = aligned + std::size_t(m - offset) * BLOCK_HEATERS;
            std::fill(row, row + BLOCK_HEATERS, 0.0f);
            blocks[b]->scatter(m, m + 1, offset, aligned);
            test::step_one(reference_kernel().step_block, f.types[block_type[b]].fleet->base(),
                           blocks[b]->households, state[b], aligned, m - offset, m - offset + 1,
                           on_scratch.data());
        }
    }
    heat_mwh = 0.0;
    std::vector<double> theta_sum(f.types.size(), 0.0);
    for (std::size_t b = 0; b < blocks.size(); ++b)
        for (int i = 0; i < blocks[b]->households.active_heaters; ++i)
            theta_sum[block_type[b]] += double(state[b].theta_c[i]);
    for (std::size_t k = 0; k < f.types.size(); ++k)
        heat_mwh += f.types[k].capacity_mwh_c * theta_sum[k];
    return power;
}

TEST(DispatchController, SwitchesTheHeatersABruteForceControllerSwitches) {
    const int start = 18 * 60, window = 60, horizon = 90;
    const SmallFleet fleet(150, start);  // 3 blocks per type, the last partial
    ASSERT_GE(fleet.fleet.types.size(), 3u) << "several types, so that ties cross types";
    const std::vector<double> base = fleet.base(window + horizon, reference_kernel());
    for (int sign : {+1, -1}) {
        // Small bids, and bids near and past the fleet's limit, where every switchable heater
        // is switched and the limits (T_max, the comfort limit) decide.
        const double limit = first_minute_limit(fleet, sign, window, base);
        for (double cap : {-1.0, 0.0, 0.25})
            for (double bid : {0.3, 2.0, 6.0, 0.9 * limit, 1.5 * limit}) {
                const PassPlan plan{sign, window, window + horizon, cap, base};
                double expected_heat = 0.0;
                const std::vector<double> expected =
                    brute_force(fleet.fleet, plan, bid, expected_heat);
                const CandidateTrace got = run_pass(fleet.fleet, plan, {CandidateTrace::at(bid)},
                                                    false, reference_kernel())[0];
                ASSERT_EQ(got.power_mw.size(), expected.size());
                for (std::size_t t = 0; t < expected.size(); ++t)
                    ASSERT_EQ(got.power_mw[t], expected[t])
                        << "sign " << sign << " cap " << cap << " bid " << bid << " minute " << t;
                EXPECT_EQ(got.heat_mwh, expected_heat) << "the same heaters, the same heat";
                // The controller did act: the dispatched power is not the base's.
                EXPECT_NE(got.power_mw, base) << "sign " << sign << " bid " << bid;
            }
    }
}

TEST(DispatchController, ABidOfZeroIsTheBaseByTheBit) {
    const int start = 7 * 60 + 30;
    const SmallFleet fleet(200, start);
    const std::vector<double> base = fleet.base(300, reference_kernel());
    for (int sign : {+1, -1}) {
        const PassPlan plan{sign, 120, 300, 0.0, base};
        const std::vector<CandidateTrace> t =
            run_pass(fleet.fleet, plan, {CandidateTrace::base(), CandidateTrace::at(0.0)}, false,
                     reference_kernel());
        EXPECT_EQ(t[1].power_mw, base);
        EXPECT_EQ(t[1].power_mw, t[0].power_mw);
        EXPECT_EQ(t[1].heat_mwh, t[0].heat_mwh);
        EXPECT_EQ(t[1].cold_episodes, t[0].cold_episodes);
        EXPECT_EQ(t[1].failed_at, -1);
    }
}

// A held bid's pass with its states kept, continued through a horizon, is the one pass over
// window and horizon by the bit (the final pass of a dispatch continues the search's); only
// the held bids keep states, and a continuation under a rebound cap is refused.
TEST(DispatchController, AHeldPassContinuedFromItsStatesIsOnePassByTheBit) {
    const int start = 17 * 60, window = 45, horizon = 75;
    const SmallFleet fleet(256, start);
    const std::vector<double> base = fleet.base(window + horizon, reference_kernel());
    for (int sign : {+1, -1}) {
        const double limit = first_minute_limit(fleet, sign, window, base);
        const PassPlan whole{sign, window, window + horizon, -1.0, base};
        PassPlan search{sign, window, window, -1.0, base};
        search.keep_states = true;
        // A bid that holds, and one past the limit that fails in the first minute.
        const std::vector<CandidateTrace> searched = run_pass(
            fleet.fleet, search, {CandidateTrace::at(0.3 * limit), CandidateTrace::at(1.5 * limit)},
            true, reference_kernel());
        ASSERT_EQ(searched[0].failed_at, -1) << "sign " << sign;
        ASSERT_GE(searched[1].failed_at, 0) << "sign " << sign;
        EXPECT_FALSE(searched[0].state.empty());
        EXPECT_TRUE(searched[1].state.empty()) << "a failing bid keeps no states";
        const std::vector<CandidateTrace> continued = run_pass(
            fleet.fleet, whole, {CandidateTrace::base(), searched[0]}, false, reference_kernel());
        const std::vector<CandidateTrace> once =
            run_pass(fleet.fleet, whole, {CandidateTrace::base(), CandidateTrace::at(0.3 * limit)},
                     false, reference_kernel());
        ASSERT_EQ(continued[1].power_mw.size(), std::size_t(window + horizon));
        EXPECT_EQ(continued[1].power_mw, once[1].power_mw) << "sign " << sign;
        EXPECT_EQ(continued[1].heat_mwh, once[1].heat_mwh);
        EXPECT_EQ(continued[1].episodes, once[1].episodes);
        EXPECT_EQ(continued[1].cold_episodes, once[1].cold_episodes);
        EXPECT_EQ(continued[1].failed_at, -1);
        EXPECT_EQ(continued[0].power_mw, once[0].power_mw);
        EXPECT_NE(continued[1].heat_mwh, continued[0].heat_mwh) << "the bid moved the fleet";

        PassPlan capped = whole;
        capped.rebound_cap = 0.5;
        EXPECT_THROW(run_pass(fleet.fleet, capped, {searched[0]}, false, reference_kernel()),
                     std::logic_error);
    }
}

TEST(DispatchController, HoldingIsMonotoneInTheBidAndNeverAboveThePowerLimit) {
    const int start = 3 * 60, window = 60;
    const SmallFleet fleet(256, start);
    const std::vector<double> base = fleet.base(window, reference_kernel());
    for (int sign : {+1, -1}) {
        const PassPlan plan{sign, window, window, -1.0, base};
        const double limit = first_minute_limit(fleet, sign, window, base);
        ASSERT_GT(limit, 0.0);
        std::vector<CandidateTrace> bids;  // from 0 to past the limit at the start
        for (int i = 0; i <= 40; ++i) bids.push_back(CandidateTrace::at(limit * 1.2 * i / 40));
        const std::vector<CandidateTrace> t =
            run_pass(fleet.fleet, plan, bids, false, reference_kernel());
        bool failed = false;
        int holding = 0;
        for (const CandidateTrace& c : t) {
            if (c.failed_at < 0) {
                EXPECT_FALSE(failed) << "bid " << c.bid << " holds above one that does not";
                ++holding;
                for (int m = 0; m < window; ++m)
                    EXPECT_LE(c.bid, c.limit_mw[std::size_t(m)] + 1e-9)
                        << "a held bid above the power limit at minute " << m;
            }
            failed = failed || c.failed_at >= 0;
        }
        EXPECT_GT(holding, 1) << "sign " << sign;
        EXPECT_TRUE(failed) << "sign " << sign << ": the grid reaches past the fleet's limit";
    }
}

// A tiny dispatch run: Sicily, August, one start, up and down.
Scenario dispatch_scenario(double cap, long heaters) {
    Scenario s = SmallFleet::scenario(heaters);
    s.dispatch().present = true;
    s.dispatch().dispatch_directions = {"up", "down"};
    s.dispatch().dispatch_start_min = {19 * 60};
    s.dispatch().dispatch_windows_min = {30, 90};
    s.dispatch().dispatch_horizon_min = 120;
    s.dispatch().dispatch_rebound_cap = cap;
    return s;
}
ModelRun dispatch_run(const kernels::Kernel& kernel, double cap = -1.0, long heaters = 192) {
    const Scenario s = dispatch_scenario(cap, heaters);
    return run_model(s, load_inputs(s), kernel);
}

TEST(Dispatch, RespectsTheReboundCapAtEveryMinute) {
    const double cap = 0.2;
    const ModelRun r = dispatch_run(reference_kernel(), cap);
    ASSERT_EQ(r.dispatches.size(), 4u);
    for (const DispatchResult& d : r.dispatches) {
        const int s = direction_kind(d.spec.direction).sign;
        EXPECT_GT(d.firm_mw, 0.0);
        for (int t = 0; t < d.spec.length_min(); ++t) {
            const double dev = s * (d.dispatched_mw[std::size_t(t)] - d.base_mw[std::size_t(t)]);
            if (t < d.spec.window_min)
                EXPECT_GE(dev, d.firm_mw) << "the firm bid is held, minute " << t;
            else
                EXPECT_GE(dev, -cap * d.firm_mw - 1e-9) << "capped rebound, minute " << t;
        }
    }
}

TEST(Dispatch, FreeReleaseReboundsAndTheFirmBidLiesInItsInterval) {
    const ModelRun r = dispatch_run(reference_kernel());
    for (const DispatchResult& d : r.dispatches) {
        EXPECT_LE(d.firm_lo_mw, d.firm_mw);
        EXPECT_GE(d.firm_hi_mw, d.firm_mw);
        EXPECT_EQ(d.replica_firm_mw.size(), 3u);
        EXPECT_GT(d.rebound_energy_mwh, 0.0) << "a held bid is paid back after the window";
        EXPECT_GE(d.firm_mw, d.open_loop_mw - std::max(0.1, 0.002 * d.firm_mw))
            << "the controller holds at least what the step delivers, to the bisection's "
               "resolution";
        EXPECT_EQ(d.dispatched_mw.size(), std::size_t(d.spec.length_min()));
    }
    // A longer window holds no more than a shorter one from the same start, to the
    // bisection's resolution (docs/model.md §20: max(0.1 MW, 0.2 % of the bracket's top)).
    for (std::size_t i : {0u, 2u})
        EXPECT_LE(r.dispatches[i + 1].firm_mw,
                  r.dispatches[i].firm_mw + std::max(0.1, 0.002 * r.dispatches[i].firm_mw));
}

// The replicas' sub-fleets stand for the whole area (weights P^n / N_r): their firm MW lie
// near the whole fleet's, a little lower on average (smaller portfolios pool less).
TEST(Dispatch, ReplicaSubFleetsStandForTheWholeArea) {
    const ModelRun r = dispatch_run(reference_kernel());
    for (const DispatchResult& d : r.dispatches) {
        ASSERT_GT(d.firm_mw, 1.0);
        EXPECT_NEAR(d.replica_mean_mw, d.firm_mw, 0.25 * d.firm_mw);
        double mean = 0.0;
        for (double g : d.replica_firm_mw) mean += g / double(d.replica_firm_mw.size());
        EXPECT_DOUBLE_EQ(mean, d.replica_mean_mw);
    }
}

// A candidate that a fleet's searches of one start and direction ran: its bid, the minutes it
// held (the window's when it held through it) and the power limit of each minute it stepped.
struct Tried {
    double bid;
    int held;
    std::vector<double> limit_mw;
};

// The search of docs/model.md §20 over candidate passes of the window as the model states it:
// the bids BidSearch places, run side by side; a held bid's margin the least of (power limit -
// b) over the window's minutes, a failing bid's minutes those it held before its first failing
// minute; the upper end just above the first minute's limit; and before the first pass what
// the fleet's earlier candidates (`tried`, to which this search's are added) show of this
// window: held if they held at least its minutes, with the margin over its minutes.
BidSearch firm_search(const ControlledFleet& f, const PassPlan& plan, double guess,
                      double guess_spread, std::vector<Tried>& tried) {
    const PassPlan first{plan.sign, plan.window, 1, plan.rebound_cap, plan.base_mw};
    const double limit =
        run_pass(f, first, {CandidateTrace::at(0.0)}, true, reference_kernel())[0].limit_mw[0];
    BidSearch s(std::max(0.0, limit) + 1e-6, plan.window, guess, guess_spread);
    auto probe = [&](double bid, int held, const std::vector<double>& limits) {
        if (held < plan.window) return BidProbe{bid, false, 0.0, held};
        double least = std::numeric_limits<double>::infinity();
        for (int m = 0; m < plan.window; ++m) least = std::min(least, limits[std::size_t(m)]);
        return BidProbe{bid, true, least - bid, 0};
    };
    std::vector<BidProbe> known;
    for (const Tried& t : tried) known.push_back(probe(t.bid, t.held, t.limit_mw));
    s.seed(known);
    while (!s.done()) {
        std::vector<CandidateTrace> bids;
        for (double b : s.next_bids()) bids.push_back(CandidateTrace::at(b));
        std::vector<BidProbe> probes;
        for (const CandidateTrace& c : run_pass(f, plan, bids, true, reference_kernel())) {
            const int held = c.failed_at < 0 ? plan.window : c.failed_at;
            probes.push_back(probe(c.bid, held, c.limit_mw));
            tried.push_back({c.bid, held, c.limit_mw});
        }
        s.record(probes);
    }
    return s;
}

// Each dispatch's b*, its candidate passes and each replica's G_r are those searches', in the
// order of docs/model.md §20: direction by direction, the longest window first, each fleet
// from its own candidates of the direction's longer windows; each sub-fleet's first, against
// its own base from its own limit, its first pair about the mean of the replicas before it, at
// 1 -+ 1 % of it after one and at 1 -+ their relative standard deviation after two or more;
// then the whole fleet's, its first pass the closing pair about the mean of every G_r.
void firm_bids_are_the_searches_of_their_fleets(const std::vector<int>& windows) {
    SCOPED_TRACE("windows " + std::to_string(windows[0]) + ", " + std::to_string(windows[1]));
    const long heaters = 192;  // three blocks a type, one a replica
    Scenario s = dispatch_scenario(-1.0, heaters);
    s.run().replicas = 3;
    s.dispatch().dispatch_horizon_min = 0;
    s.dispatch().dispatch_windows_min = windows;
    const SmallFleet whole(s, 19 * 60, reference_kernel());
    ASSERT_EQ(whole.run.dispatches.size(), 4u);
    const std::vector<long> replica_n = replica_heaters(heaters, 3);
    // Per direction: every fleet's candidates so far (the whole fleet's last).
    std::map<int, std::vector<std::vector<Tried>>> tried;
    std::vector<const DispatchResult*> order;
    for (const DispatchResult& d : whole.run.dispatches) order.push_back(&d);
    std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
        if (a->spec.direction != b->spec.direction) return a->spec.direction < b->spec.direction;
        return a->spec.window_min > b->spec.window_min;
    });
    auto mean_of = [](const std::vector<double>& g) {
        double m = 0.0;
        for (double v : g) m += v / double(g.size());
        return m;
    };
    for (const DispatchResult* dp : order) {
        const DispatchResult& d = *dp;
        const int sign = direction_kind(d.spec.direction).sign;
        std::vector<std::vector<Tried>>& fleets = tried[sign];
        fleets.resize(replica_n.size() + 1);
        ASSERT_EQ(d.base_mw, whole.base(d.spec.length_min(), reference_kernel()));
        ASSERT_EQ(d.replica_firm_mw.size(), replica_n.size());
        std::vector<double> before;  // G_r of the replicas searched so far
        for (int rep = 0; rep < int(replica_n.size()); ++rep) {
            const ControlledFleet part =
                area_fleet(whole.context, whole.month, 0, 0, rep, replica_n[std::size_t(rep)]);
            const std::vector<double> zero(std::size_t(d.spec.window_min), 0.0);
            const std::vector<double> part_base =
                run_pass(part, {+1, 0, d.spec.window_min, -1.0, zero}, {CandidateTrace::base()},
                         false, reference_kernel())[0]
                    .power_mw;
            const PassPlan part_plan{sign, d.spec.window_min, d.spec.window_min, -1.0, part_base};
            const double mean = before.empty() ? 0.0 : mean_of(before);
            double spread = 0.01;
            if (before.size() >= 2 && mean > 0.0) {
                double squares = 0.0;
                for (double v : before) squares += (v - mean) * (v - mean);
                spread = std::sqrt(squares / double(before.size() - 1)) / mean;
            }
            const BidSearch g =
                firm_search(part, part_plan, mean, spread, fleets[std::size_t(rep)]);
            EXPECT_EQ(d.replica_firm_mw[std::size_t(rep)], g.lo())
                << d.spec.window_min << " sign " << sign << " replica " << rep;
            before.push_back(g.lo());
        }
        const PassPlan plan{sign, d.spec.window_min, d.spec.window_min, -1.0, d.base_mw};
        const BidSearch w = firm_search(whole.fleet, plan, mean_of(before), 0.0, fleets.back());
        EXPECT_EQ(d.firm_mw, w.lo()) << d.spec.window_min << " sign " << sign;
        EXPECT_EQ(d.candidate_passes, w.passes()) << d.spec.window_min << " sign " << sign;
        // The final figures are b*'s own (the search's pass of b*, continued), by the bit.
        const CandidateTrace at_firm = run_pass(whole.fleet, plan, {CandidateTrace::at(d.firm_mw)},
                                                false, reference_kernel())[0];
        EXPECT_EQ(d.dispatched_mw, at_firm.power_mw) << d.spec.window_min << " sign " << sign;
        EXPECT_EQ(d.cold_share_dispatch, at_firm.cold_episodes / at_firm.episodes);
    }
}

TEST(Dispatch, TheFirmBidsAreTheSearchesOfTheirFleets) {
    // Windows far apart, and a minute apart, where the longer window's bracket is topped by
    // the shorter one's failing bid and b* lies just under it.
    for (const std::vector<int>& windows : {std::vector<int>{30, 90}, std::vector<int>{30, 31}})
        firm_bids_are_the_searches_of_their_fleets(windows);
}

// Without a horizon the heat the bid stored is still in the tanks at its end: more than base
// after an up bid, less after a down one.
TEST(Dispatch, TheStoredHeatHasTheBidsSign) {
    Scenario s = SmallFleet::scenario(192);
    s.dispatch().present = true;
    s.dispatch().dispatch_start_min = {19 * 60};
    s.dispatch().dispatch_windows_min = {60};
    s.dispatch().dispatch_horizon_min = 0;
    const ModelRun r = run_model(s, load_inputs(s), reference_kernel());
    ASSERT_EQ(r.dispatches.size(), 2u);
    for (const DispatchResult& d : r.dispatches) {
        const int sign = direction_kind(d.spec.direction).sign;
        EXPECT_GT(sign * d.stored_mwh_at_horizon, 0.0);
        EXPECT_GT(sign * d.net_energy_mwh, 0.0);
        EXPECT_EQ(d.rebound_energy_mwh, 0.0);
    }
}

// With several measured days every figure is the day's of the smallest firm MW; measured day
// d of a run is the only measured day of a run with d more warm-up days (the same streams).
TEST(Dispatch, SeveralMeasuredDaysReportTheDayOfTheSmallestFirmBid) {
    auto run = [](int warmup, int days) {
        Scenario s = SmallFleet::scenario(128);
        s.run().warmup_days = warmup;
        s.run().measured_days = days;
        s.dispatch().present = true;
        s.dispatch().dispatch_start_min = {19 * 60};
        s.dispatch().dispatch_windows_min = {60};
        s.dispatch().dispatch_horizon_min = 30;
        return run_model(s, load_inputs(s), reference_kernel()).dispatches;
    };
    const auto both = run(2, 2), first = run(2, 1), second = run(3, 1);
    ASSERT_EQ(both.size(), 2u);
    bool days_differ = false;
    for (std::size_t i = 0; i < both.size(); ++i) {
        const bool second_smaller = second[i].firm_mw < first[i].firm_mw;
        days_differ = days_differ || second[i].firm_mw != first[i].firm_mw;
        EXPECT_EQ(both[i].firm_mw, std::min(first[i].firm_mw, second[i].firm_mw)) << i;
        EXPECT_EQ(both[i].measured_day, second_smaller ? 1 : 0) << i;
        EXPECT_EQ(both[i].dispatched_mw, (second_smaller ? second : first)[i].dispatched_mw);
    }
    EXPECT_TRUE(days_differ) << "the two days must differ for the choice to be seen";
}

// Past midnight on the next day's draws: a dispatch's base is the events' base of the same
// start (docs/model.md §19, §20), and its open-loop step is the event's delivered power.
TEST(Dispatch, RunsPastMidnightOnTheEventsBaseAndStep) {
    Scenario s = test::with_events(SmallFleet::scenario(128), 23 * 60, 60, 120);
    s.dispatch().present = true;
    s.dispatch().dispatch_start_min = {23 * 60};
    s.dispatch().dispatch_windows_min = {60};
    s.dispatch().dispatch_horizon_min = 120;
    const ModelRun r = run_model(s, load_inputs(s), reference_kernel());
    ASSERT_EQ(r.dispatches.size(), r.events.size());
    for (std::size_t i = 0; i < r.events.size(); ++i) {
        const EventResult& e = r.events[i];
        const DispatchResult& d = r.dispatches[i];
        ASSERT_EQ(d.spec.direction, e.spec.direction);
        ASSERT_EQ(d.base_mw.size(), e.base_mw.size());
        for (std::size_t m = 0; m < e.base_mw.size(); ++m)
            EXPECT_NEAR(d.base_mw[m], e.base_mw[m], 1e-9 * (1.0 + e.base_mw[m])) << m;
        EXPECT_NEAR(d.open_loop_mw, e.delivered_mw, 1e-9 * (1.0 + std::abs(e.delivered_mw)));
        EXPECT_NEAR(d.potential_mw, e.potential_mw, 1e-12);
    }
}

// [dispatch] is read from its own table, without [activation], and so are its checks: a file
// with only [activation] has no dispatches, one with only [dispatch] has them and has its
// cross rules applied (each table by its own presence flag).
TEST(DispatchScenario, DispatchTableIsReadAndChecked) {
    test::TempDir dir;
    const std::string head = "[run]\nheaters = 64\n[dispatch]\n";
    const Scenario s = load_scenario(dir.write(
        "a.toml", head + "directions = [\"up\"]\nstart_min = [600, 60]\nwindows_min = [30]\n"));
    EXPECT_TRUE(s.dispatch().present);
    EXPECT_FALSE(s.activation().present);
    const std::vector<DispatchSpec> specs = scenario_dispatches(s.dispatch(), {});
    ASSERT_EQ(specs.size(), 2u);
    EXPECT_EQ(specs[0].start_min, 60);
    const Scenario events = load_scenario(
        dir.write("b.toml", "[run]\nheaters = 64\n[activation]\nwindows_min = [30]\n"));
    EXPECT_TRUE(events.activation().present);
    EXPECT_FALSE(events.dispatch().present);
    EXPECT_TRUE(scenario_dispatches(events.dispatch(), {}).empty());
    test::expect_input_error(
        [&] { load_scenario(dir.write("c.toml", head + "rebound_cap = -0.5\n")); },
        {"c.toml:4", "dispatch.rebound_cap = -0.5", "-1 (free release)"});
    test::expect_input_error(
        [&] {
            load_scenario(dir.write("d.toml", head + "start_min = [0]\nstart_step_min = 60\n"));
        },
        {"d.toml:5", "not both"});
}

// The lower bound at a confidence level: b* - t(0.5 + c/2, R - 1) sd(G) / sqrt(R), by hand.
TEST(Products, TheLowerBoundAtTheProductsConfidence) {
    DispatchResult d;
    d.firm_mw = 10.0;
    d.replica_firm_mw = {9.0, 10.0, 11.0, 10.0};  // sd = sqrt(2/3), SE = sd / 2
    const double se = std::sqrt(2.0 / 3.0) / 2.0;
    EXPECT_NEAR(firm_lower_bound(d, 0.95), 10.0 - 3.182446305284263 * se, 1e-9);
    EXPECT_NEAR(firm_lower_bound(d, 0.90), 10.0 - 2.353363434801823 * se, 1e-9);
    d.replica_firm_mw = {9.0};
    EXPECT_TRUE(std::isnan(firm_lower_bound(d, 0.95)));
}

// Qualification by hand: the smallest lower bound over the product's starts binds; below the
// minimum it is 0; a full activation under a minute is never passed.
TEST(Products, QualifyAtTheSmallestLowerBoundOverTheStarts) {
    Scenario s = SmallFleet::scenario(64);
    Product p;
    p.name = "block";
    p.directions = {Direction::Down};
    p.window_min = 60;
    p.starts = {600, 660, 720};
    p.min_mw = 5.0;
    auto dispatch = [&](int start, double firm, double peak) {
        DispatchResult d;
        d.area = 0;
        d.month = s.run().months[0];
        d.spec = {Direction::Down, start, 60, 30, -1.0};
        d.firm_mw = firm;
        d.replica_firm_mw = {firm - 1.0, firm + 1.0, firm};
        d.rebound_peak_mw = peak;
        return d;
    };
    const std::vector<DispatchResult> all{dispatch(600, 20.0, 1.0), dispatch(660, 12.0, 2.0),
                                          dispatch(720, 15.0, 3.0)};
    const ProductResult q = qualify_products(s.run(), {p}, all).at(0);
    EXPECT_EQ(q.binding_start_min, 660);
    EXPECT_EQ(q.criterion, "firm_lower_bound");
    EXPECT_DOUBLE_EQ(q.firm_lo_mw, firm_lower_bound(all[1], 0.95));
    EXPECT_DOUBLE_EQ(q.qualified_mw, q.firm_lo_mw);
    EXPECT_EQ(q.rebound_peak_mw, 2.0);
    p.min_mw = 12.0;  // above the binding lower bound
    const ProductResult below = qualify_products(s.run(), {p}, all).at(0);
    EXPECT_EQ(below.criterion, "below_minimum");
    EXPECT_EQ(below.qualified_mw, 0.0);
    p.min_mw = 1.0;
    p.full_activation_min = 0.5;
    const ProductResult fcr = qualify_products(s.run(), {p}, all).at(0);
    EXPECT_EQ(fcr.criterion, "not_resolvable");
    EXPECT_EQ(fcr.qualified_mw, 0.0);
}

class DispatchKernel : public test::KernelTest {};

TEST_P(DispatchKernel, EveryKernelAndThreadCountGivesTheReferenceBits) {
    // Each type's last block of 5 heaters: a partial lane group of every kernel's width, which
    // the SIMD kernels form differently from the reference (one lane at a time).
    constexpr long heaters = 3 * kernels::BLOCK_HEATERS + 5;
    const ModelRun expected = dispatch_run(reference_kernel(), -1.0, heaters);
    for (int threads : {1, 2}) {
        tbb::task_arena arena(threads);
        ModelRun got;
        arena.execute([&] { got = dispatch_run(kernel(), -1.0, heaters); });
        ASSERT_EQ(got.dispatches.size(), expected.dispatches.size());
        for (std::size_t i = 0; i < got.dispatches.size(); ++i) {
            const DispatchResult &a = got.dispatches[i], &b = expected.dispatches[i];
            EXPECT_EQ(a.firm_mw, b.firm_mw) << i << " threads " << threads;
            EXPECT_EQ(a.replica_firm_mw, b.replica_firm_mw) << i;
            EXPECT_EQ(a.dispatched_mw, b.dispatched_mw) << i;
            EXPECT_EQ(a.base_mw, b.base_mw) << i;
            EXPECT_EQ(a.open_loop_mw, b.open_loop_mw) << i;
            EXPECT_EQ(a.stored_mwh_at_horizon, b.stored_mwh_at_horizon) << i;
            EXPECT_EQ(a.cold_share_dispatch, b.cold_share_dispatch) << i;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, DispatchKernel, test::every_kernel(), test::kernel_name);

}  // namespace
}  // namespace ewhflex
