// The whole method for one scenario (docs/model.md §6-§10, §19), composed of its steps:
// sub-aggregate types (subaggregate_types.hpp), T_0^min and set-points (set_points.hpp), one
// simulation per type under its condition list (condition_list.hpp, run_simulations.hpp),
// aggregation into areas (area_profiles.hpp), flexibility with intervals (area_months.hpp)
// and activation events (event_results.hpp).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <vector>

#include "area_months.hpp"
#include "battery_identification.hpp"
#include "condition_tallies.hpp"
#include "dispatch_run.hpp"
#include "event_results.hpp"
#include "inputs.hpp"
#include "kernel_table.hpp"
#include "product_results.hpp"
#include "set_points.hpp"
#include "simulation_cache.hpp"
#include "subaggregate_types.hpp"
#include "t0min.hpp"

namespace ewhflex {

struct Scenario;

struct ModelRun {
    std::vector<SubaggregateType> types;
    QuarterVolumes quarter_p99_l{};
    SetPointTable set_points;  // (class, month index)
    ConditionTallies tallies;  // (type, month index, kind), the full sample
    // Nominal power in MW of each (selected area, type): P_area * zone% * class%.
    Eigen::MatrixXd nominal_mw;
    std::vector<AreaMonth> area_months;  // ordered by area, then month
    std::vector<AreaBattery> batteries;  // docs/model.md §22, ordered by area, then month
    // Activation events, ordered by area, month, direction, start, window; empty without an
    // [activation] table.
    std::vector<EventResult> events;
    // Dispatches (docs/model.md §20), ordered by area, month, then scenario_dispatches();
    // and the products' qualification (§21), by area, month, product, direction. Empty
    // without a [dispatch] table.
    std::vector<DispatchResult> dispatches;
    std::vector<ProductResult> products;
};

struct Progress {
    std::function<void(int done, int total)> on_simulation_done;  // one per simulation piece
    // When set, polled between heater blocks (and chunks of T_0^min profiles): run_model then
    // throws Cancelled (cancel.hpp).
    const std::atomic<bool>* cancel = nullptr;
    // One per dispatch and day this process computes (its share under all_ranks).
    std::function<void(int done, int total)> on_dispatch_done;
};

// Who runs the simulations: this process alone, or every rank of the job (cluster.hpp), each
// its part (work_split.hpp), the tallies summed into rank 0, and likewise its dispatches
// (dispatch_assignment.hpp), their results sent to rank 0. With all_ranks only rank 0 gets
// the full result; the other ranks return after sending their tallies and dispatches, with
// partial tallies, no area_months nor dispatches, and write nothing.
enum class Spread { this_process, all_ranks };

// `progress` counts this process's simulation pieces (a whole type each when alone). The
// cache is used only when the process runs alone.
ModelRun run_model(const Scenario& s, const Inputs& in, const kernels::Kernel& kernel,
                   const Progress& progress = {}, SimulationCache* cache = nullptr,
                   Spread spread = Spread::this_process);

}  // namespace ewhflex
