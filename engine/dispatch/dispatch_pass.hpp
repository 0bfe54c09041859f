// The priority controller of docs/model.md §20 and one pass of it: the fleet (an area's heaters
// of every type, or one replica's sub-fleet) stepped minute by minute from its base states at
// the dispatch start, each minute the thermostats deciding first and the controller then
// switching heaters so that the fleet's power meets the target with the least excess. Several
// candidate bids share a pass (their states are separate; the flows and households are read
// once), and a candidate that fails to hold its bid stops there.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "kernel_table.hpp"
#include "type_fleet.hpp"

namespace ewhflex {

// One type of the controlled fleet, in type order.
struct FleetType {
    const TypeFleet* fleet;
    double weight_mw;       // MW of one simulated heater when on: P^n_sA / N (of the fleet)
    double heater_mw;       // P^n of one real heater of the class, MW
    double capacity_mwh_c;  // the real heaters one simulated heater stands for, times rho V S_w
    float theta_max;        // T_max - T_sp, in the kernels' theta = T - T_sp
    float theta_lo;         // T_0^min - T_sp: the comfort limit of switching off
};

struct ControlledFleet {
    std::vector<FleetType> types;
    int replica = -1;  // the blocks of one replica only; -1: every block
};

// The fleet's power from the heaters on per type: sum over types, in type order, of weight x
// count. The one expression of fleet power, for the base and the dispatched fleet alike, so
// that a bid of 0 gives the base's bits.
double fleet_power_mw(const ControlledFleet& fleet, std::span<const std::int64_t> on_per_type);

struct PassPlan {
    int sign;    // s: +1 up, -1 down
    int window;  // D, minutes
    int length;  // minutes stepped from the start: D for a candidate, D + H for the final pass
    double rebound_cap = -1.0;                  // c after the window; -1: free release
    std::span<const double> base_mw;            // P_base(t), t = 0 .. length - 1 since the start
    const std::atomic<bool>* cancel = nullptr;  // polled every minute (cancel.hpp)
    // The states of the bids that held through the pass, kept in their traces (so that a later
    // pass continues one instead of stepping its window again).
    bool keep_states = false;
};

// What the pass gives per candidate.
struct CandidateTrace {
    double bid = 0.0;
    bool controlled = true;  // false: the base itself, stepped beside the bids for reference
    int failed_at = -1;      // first minute of the window (since the start) not held; -1: none
    std::vector<double> power_mw;  // P(t) after switching, t = 0 .. (last stepped minute)
    // The power limit of the direction at t, before switching, while the controller switches
    // (a bid's window, or its whole pass under a rebound cap; never for the base).
    std::vector<double> limit_mw;
    double episodes = 0.0, cold_episodes = 0.0;  // real heaters' episodes from the start on
    double heat_mwh = 0.0;  // sum of capacity x theta over the fleet after the last minute
    // The fleet's states after the last minute (per block of the pass), when the plan kept
    // them. A trace given to run_pass with its states is continued from them: released at
    // its last minute, as free release does at a window's end.
    std::vector<kernels::ThermalBlock> state;

    static CandidateTrace at(double bid) {
        CandidateTrace t;
        t.bid = bid;
        return t;
    }
    static CandidateTrace base() {
        CandidateTrace t;
        t.controlled = false;
        return t;
    }
};

// Steps the candidates from the fleet's cursor (the dispatch start) for plan.length minutes,
// or, for a controlled candidate, until its first failure when `stop_on_fail`; a trace with
// states from its last minute on, without the controller (free release only).
std::vector<CandidateTrace> run_pass(const ControlledFleet& fleet, const PassPlan& plan,
                                     std::vector<CandidateTrace> candidates, bool stop_on_fail,
                                     const kernels::Kernel& kernel);

}  // namespace ewhflex
