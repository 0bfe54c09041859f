// The dispatches of a run (docs/model.md §20): for every area, month and dispatch spec, the
// firm MW the priority controller holds through the window (a bracketed search on the bid), its
// interval from the replicas dispatched alone, and for the firm bid the trajectory, rebound,
// recovery, net and stored energy and cold shares, beside the open-loop step's delivered MW
// and the potential Delta P for the same start and window.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <deque>
#include <functional>
#include <vector>

#include "dispatch_pass.hpp"
#include "dispatch_spec.hpp"
#include "draw_model.hpp"
#include "inputs.hpp"
#include "interval.hpp"
#include "kernel_table.hpp"
#include "set_points.hpp"
#include "subaggregate_types.hpp"

namespace ewhflex {

struct Scenario;

// Every field travels from the rank that computes it to rank 0 (dispatch_codec.cpp: a field
// added here is added there).
struct DispatchResult {
    std::size_t area;  // index into Scenario::areas
    int month;
    DispatchSpec spec;
    int measured_day = 0;  // the day of the smallest firm MW, whose figures these are
    double firm_mw = 0.0;
    double firm_lo_mw = 0.0, firm_hi_mw = 0.0;  // 95 % interval, centred on firm_mw
    std::vector<double> replica_firm_mw;        // G_r of every replica's sub-fleet
    double replica_mean_mw = 0.0;               // mean(G_r): smaller fleets pool less
    double open_loop_mw = 0.0;  // the set-point step's delivered MW for the same start, window
    double potential_mw = 0.0;  // Delta P of the steady profiles for the same start, window
    double battery_mw = 0.0;    // the virtual battery's flat bid (docs/model.md §22)
    double battery_refined_mw = 0.0;  // the refined battery's (docs/model.md §22)
    double rebound_peak_mw = 0.0, rebound_energy_mwh = 0.0;
    int recovery_min = 0;
    double net_energy_mwh = 0.0;
    double stored_mwh_at_horizon = 0.0;  // heat still stored relative to base at the end
    double cold_share_base = 0.0, cold_share_dispatch = 0.0;
    int candidate_passes = 0;  // of the whole fleet's search for the firm bid
    // Minute t = 0 .. window + horizon - 1 after the start, at the firm bid.
    std::vector<double> base_mw, dispatched_mw, delta_se_mw;
};

struct DispatchContext {
    const Scenario& scenario;
    const Inputs& inputs;
    const std::vector<SubaggregateType>& types;
    const Eigen::MatrixXd& nominal_mw;  // (area, type)
    const SetPointTable& set_points;
    const DrawModel& draws;
    const kernels::Kernel& kernel;
    const std::atomic<bool>* cancel = nullptr;
    // After each dispatch of each day this rank computes, out of the rank's share.
    std::function<void(int done, int total)> on_done;
    // This process's rank of `ranks` computing the dispatches (dispatch_assignment.hpp).
    int rank = 0;
    int ranks = 1;
};

// One month's type fleets for one measured day (every type of the run, in type order), with
// the step constants they hold; and the controlled fleet of one area, or of one replica's
// sub-fleet (replica >= 0, `heaters` its heaters per type).
struct MonthFleets {
    std::deque<kernels::StepParams> params;  // stable addresses: the fleets keep references
    std::vector<const kernels::StepParams*> base, held_up, held_down;  // per type
    std::deque<TypeFleet> fleets;                                      // per type
};
MonthFleets month_fleets(const DispatchContext& c, std::size_t month_index, int measured_day);
ControlledFleet area_fleet(const DispatchContext& c, const MonthFleets& m, std::size_t area,
                           std::size_t month_index, int replica, long heaters);

// Ordered by area, month, then the order of scenario_dispatches(); empty without [dispatch].
// With several ranks every rank computes its units (dispatch_assignment.hpp) and sends their
// results to rank 0 (a collective: every rank calls it), which alone returns them all; the
// others return an empty list. potential_mw, battery_mw and battery_refined_mw are left 0:
// rank 0 fills them from the summed tallies (model_run.cpp).
std::vector<DispatchResult> run_dispatches(const DispatchContext& c,
                                           const std::vector<DispatchSpec>& specs);

// The lower bound of a dispatch's firm MW at `confidence` (two-sided interval, Student's t
// over the replicas); NaN with a single replica.
double firm_lower_bound(const DispatchResult& d, double confidence);

}  // namespace ewhflex
