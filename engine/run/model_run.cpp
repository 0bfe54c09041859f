#include "model_run.hpp"

#include "cluster.hpp"
#include "interval.hpp"
#include "run_simulations.hpp"
#include "run_table.hpp"
#include "scenario.hpp"

namespace ewhflex {

ModelRun run_model(const Scenario& s, const Inputs& in, const kernels::Kernel& kernel,
                   const Progress& progress, SimulationCache* cache, Spread spread) {
    ModelRun r;
    r.types = subaggregate_types(s.run(), in);
    r.nominal_mw = nominal_powers_mw(s.run(), in, r.types);
    const DrawModel draws(s, in.hot_water_share_percent);
    r.quarter_p99_l =
        quarter_volume_p99_l(draws, s.run().seed, s.run().t0min_profiles, progress.cancel);
    r.set_points = SetPointTable(s, in, r.quarter_p99_l);

    const int replicas = replicas_used(s.run());
    const std::vector<long> replica_n = replica_heaters(s.run().heaters, replicas);
    const std::vector<EventSpec> event_specs = scenario_events(s.activation());
    EventAccumulator event_sums(event_specs, s.run().areas.size(), s.run().months.size(), replica_n,
                                s.run().heaters, s.run().measured_days);
    const SimulationJobs jobs{r.types,
                              r.set_points,
                              event_specs,
                              draws,
                              kernel,
                              cache,
                              progress.cancel,
                              spread == Spread::all_ranks ? cluster::rank() : 0,
                              spread == Spread::all_ranks ? cluster::size() : 1,
                              progress.on_simulation_done,
                              [&](std::size_t t, const ReplicaTallies<EventTally>& event_replica) {
                                  event_sums.add_type(r.nominal_mw.col(Eigen::Index(t)),
                                                      in.classes[r.types[t].ewh_class].power_w,
                                                      event_replica);
                              }};
    RunTallies tallies = run_simulations(s, in, jobs);
    r.tallies = std::move(tallies.total);
    // The dispatches need no tallies: every rank computes its share, and rank 0 gets them all.
    const std::vector<DispatchSpec> dispatch_specs = scenario_dispatches(s.dispatch(), in.products);
    if (!dispatch_specs.empty()) {
        const DispatchContext context{s,
                                      in,
                                      r.types,
                                      r.nominal_mw,
                                      r.set_points,
                                      draws,
                                      kernel,
                                      progress.cancel,
                                      progress.on_dispatch_done,
                                      jobs.rank,
                                      jobs.ranks};
        r.dispatches = run_dispatches(context, dispatch_specs);
    }
    if (jobs.rank != 0) return r;  // rank 0 has every rank's tallies and dispatches, and writes

    const AreaProfiles full(r.nominal_mw, r.tallies,
                            double(s.run().heaters) * s.run().measured_days);
    std::vector<AreaProfiles> parts;
    for (int rep = 0; rep < replicas; ++rep)
        parts.emplace_back(r.nominal_mw, tallies.replicas[std::size_t(rep)],
                           double(replica_n[std::size_t(rep)]) * s.run().measured_days);
    const Interval interval(replicas);
    r.area_months = area_months(s, full, parts, interval);
    std::vector<HeaterSample> replica_samples;
    for (int rep = 0; rep < replicas; ++rep)
        replica_samples.push_back({tallies.replicas[std::size_t(rep)], parts[std::size_t(rep)],
                                   double(replica_n[std::size_t(rep)]) * s.run().measured_days});
    r.batteries = area_batteries(s, in, r.types, r.nominal_mw,
                                 {r.tallies, full, double(s.run().heaters) * s.run().measured_days},
                                 replica_samples, interval);
    if (!event_specs.empty()) r.events = event_sums.results(s.run().months, full, interval);
    if (!dispatch_specs.empty()) {
        // What the summed tallies give: the steady profiles' potential and the batteries' bids.
        for (std::size_t i = 0; i < r.dispatches.size(); ++i) {
            DispatchResult& d = r.dispatches[i];
            const std::size_t month_index = i / dispatch_specs.size() % s.run().months.size();
            d.potential_mw =
                window_potential_mw(full, d.area, month_index, direction_kind(d.spec.direction),
                                    d.spec.start_min, d.spec.window_min);
            const AreaBattery& b = battery_of(r.batteries, d.area, d.month);
            const int sign = direction_kind(d.spec.direction).sign;
            d.battery_mw = battery_flat_bid(b.value, sign, d.spec.start_min, d.spec.window_min);
            d.battery_refined_mw =
                battery_flat_bid(b.refined, sign, d.spec.start_min, d.spec.window_min);
        }
        r.products = qualify_products(s.run(), in.products, r.dispatches);
    }
    return r;
}

}  // namespace ewhflex
