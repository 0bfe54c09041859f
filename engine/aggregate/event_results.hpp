// Area-level results of activation events (docs/model.md, "Activation events"): each type's
// integer tallies scaled by its nominal power and added in type order, then the per-event
// figures of events.csv and the trajectories of activation.csv.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "activation.hpp"
#include "area_profiles.hpp"
#include "interval.hpp"
#include "replica_tallies.hpp"
#include "simulation.hpp"

namespace ewhflex {

struct EventResult {
    std::size_t area;  // index into Scenario::areas
    int month;
    EventSpec spec;
    double potential_mw = 0.0;  // Delta P of the steady operating conditions, same tau and window
    double delivered_mw = 0.0;  // min over the window of s * delta
    // delivered_mw corrected for the bias of a window minimum, and its 95 % interval from the
    // replicas, centred on it (docs/model.md §19, as for Delta P in §16).
    double delivered_corrected_mw = 0.0;
    double delivered_lo_mw = 0.0, delivered_hi_mw = 0.0;
    double delivered_mean_mw = 0.0;  // mean over the window of s * delta
    double window_energy_mwh = 0.0;
    double rebound_peak_mw = 0.0;
    double rebound_energy_mwh = 0.0;
    int recovery_min = 0;
    double net_energy_mwh = 0.0;
    double cold_share_base = 0.0, cold_share_event = 0.0;
    // Minute t = 0 .. window + horizon - 1 after the start.
    std::vector<double> base_mw, event_mw, delta_se_mw;
};

// Sums the types' event tallies into areas, deterministically: add_type is called in type order.
class EventAccumulator {
  public:
    // events: the scenario's event specs; months: how many months; one setup event per
    // (month index, spec), month-major.
    EventAccumulator(std::vector<EventSpec> events, std::size_t areas, std::size_t months,
                     std::vector<long> replica_heaters, long heaters, int measured_days);
    // nominal_mw: the type's nominal power in each area; heater_power_w: its class's P^n.
    void add_type(const Eigen::VectorXd& nominal_mw, double heater_power_w,
                  const ReplicaTallies<EventTally>& event_replica);
    // The results per (area, month, spec), with the potential from the steady margins of
    // the full sample's profiles.
    std::vector<EventResult> results(const std::vector<int>& months, const AreaProfiles& steady,
                                     const Interval& interval) const;

  private:
    struct Sums {
        std::vector<double> base, event;                 // full sample, MW
        std::vector<std::vector<double>> replica_delta;  // [replica][minute], MW
        double base_episodes = 0, base_cold = 0, event_episodes = 0, event_cold = 0;
    };
    Sums& sums(std::size_t area, std::size_t month, std::size_t spec) {
        return sums_[(area * months_ + month) * events_.size() + spec];
    }
    const Sums& sums(std::size_t area, std::size_t month, std::size_t spec) const {
        return sums_[(area * months_ + month) * events_.size() + spec];
    }

    std::vector<EventSpec> events_;
    std::size_t areas_, months_;
    std::vector<long> replica_heaters_;
    long heaters_;
    int measured_days_;
    std::vector<Sums> sums_;
};

// The metrics of one event from its signed deviation s * delta(t) (docs/model.md §19: delivered,
// energies, rebound, recovery); exposed for the tests.
void event_metrics(const EventSpec& spec, const std::vector<double>& delta_mw, EventResult& r);

}  // namespace ewhflex
