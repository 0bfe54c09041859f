#include "event_results.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ewhflex {

EventAccumulator::EventAccumulator(std::vector<EventSpec> events, std::size_t areas,
                                   std::size_t months, std::vector<long> replica_heaters,
                                   long heaters, int measured_days)
    : events_(std::move(events)),
      areas_(areas),
      months_(months),
      replica_heaters_(std::move(replica_heaters)),
      heaters_(heaters),
      measured_days_(measured_days),
      sums_(areas * months * events_.size()) {
    for (std::size_t a = 0; a < areas; ++a)
        for (std::size_t mi = 0; mi < months; ++mi)
            for (std::size_t e = 0; e < events_.size(); ++e) {
                Sums& s = sums(a, mi, e);
                const std::size_t n = std::size_t(events_[e].length_min());
                s.base.assign(n, 0.0);
                s.event.assign(n, 0.0);
                s.replica_delta.assign(replica_heaters_.size(), std::vector<double>(n, 0.0));
            }
}

void EventAccumulator::add_type(const Eigen::VectorXd& nominal_mw, double heater_power_w,
                                const ReplicaTallies<EventTally>& event_replica) {
    const double samples = double(heaters_) * measured_days_;
    for (std::size_t a = 0; a < areas_; ++a) {
        const double nominal = nominal_mw(Eigen::Index(a));
        if (nominal <= 0.0) continue;
        // Episodes of the area's real heaters: the type stands for nominal / P^n heaters.
        const double heaters = nominal / heater_power_w;
        for (std::size_t mi = 0; mi < months_; ++mi)
            for (std::size_t e = 0; e < events_.size(); ++e) {
                Sums& s = sums(a, mi, e);
                const std::size_t index = mi * events_.size() + e;
                const std::size_t n = s.base.size();
                std::vector<std::int64_t> base(n, 0), event(n, 0);
                for (std::size_t r = 0; r < event_replica.replicas(); ++r) {
                    const EventTally& t = event_replica(r, index);
                    const double replica_samples = double(replica_heaters_[r]) * measured_days_;
                    for (std::size_t m = 0; m < n; ++m) {
                        base[m] += t.base_on[m];
                        event[m] += t.event_on[m];
                        s.replica_delta[r][m] +=
                            nominal * double(t.event_on[m] - t.base_on[m]) / replica_samples;
                    }
                    s.base_episodes += heaters * double(t.base_episodes);
                    s.base_cold += heaters * double(t.base_cold);
                    s.event_episodes += heaters * double(t.event_episodes);
                    s.event_cold += heaters * double(t.event_cold);
                }
                for (std::size_t m = 0; m < n; ++m) {
                    s.base[m] += nominal * double(base[m]) / samples;
                    s.event[m] += nominal * double(event[m]) / samples;
                }
            }
    }
}

void event_metrics(const EventSpec& spec, const std::vector<double>& delta_mw, EventResult& r) {
    const double s = direction_kind(spec.direction).sign;
    r.delivered_mw = std::numeric_limits<double>::infinity();
    r.window_energy_mwh = 0.0;
    for (int t = 0; t < spec.window_min; ++t) {
        const double v = s * delta_mw[std::size_t(t)];
        r.delivered_mw = std::min(r.delivered_mw, v);
        r.window_energy_mwh += v / 60.0;
    }
    r.delivered_mean_mw = r.window_energy_mwh * 60.0 / spec.window_min;
    r.rebound_peak_mw = 0.0;
    r.rebound_energy_mwh = 0.0;
    r.net_energy_mwh = 0.0;
    for (int t = 0; t < spec.length_min(); ++t) r.net_energy_mwh += delta_mw[std::size_t(t)] / 60.0;
    for (int t = spec.window_min; t < spec.length_min(); ++t) {
        const double opposite = -s * delta_mw[std::size_t(t)];
        r.rebound_peak_mw = std::max(r.rebound_peak_mw, opposite);
        r.rebound_energy_mwh += std::max(0.0, opposite) / 60.0;
    }
    // The minutes after the window until 90 % of the rebound energy has accrued.
    r.recovery_min = 0;
    double accrued = 0.0;
    for (int t = spec.window_min; t < spec.length_min() && r.rebound_energy_mwh > 0.0; ++t) {
        accrued += std::max(0.0, -s * delta_mw[std::size_t(t)]) / 60.0;
        if (accrued >= 0.9 * r.rebound_energy_mwh) {
            r.recovery_min = t - spec.window_min + 1;
            break;
        }
    }
}

std::vector<EventResult> EventAccumulator::results(const std::vector<int>& months,
                                                   const AreaProfiles& steady,
                                                   const Interval& interval) const {
    std::vector<EventResult> out;
    for (std::size_t a = 0; a < areas_; ++a)
        for (std::size_t mi = 0; mi < months_; ++mi)
            for (std::size_t e = 0; e < events_.size(); ++e) {
                const EventSpec& spec = events_[e];
                const Sums& s = sums(a, mi, e);
                EventResult r;
                r.area = a;
                r.month = months[mi];
                r.spec = spec;
                const std::size_t n = s.base.size();
                std::vector<double> delta(n);
                for (std::size_t m = 0; m < n; ++m) delta[m] = s.event[m] - s.base[m];
                event_metrics(spec, delta, r);
                // The delivered power of each replica, for its interval (as for Delta P).
                std::vector<double> replica_delivered;
                for (const std::vector<double>& d : s.replica_delta) {
                    EventResult part;
                    event_metrics(spec, d, part);
                    replica_delivered.push_back(part.delivered_mw);
                }
                const double half = interval.half_width(replica_delivered);
                const double centre =
                    r.delivered_mw - interval.bias(replica_delivered, r.delivered_mw);
                r.delivered_corrected_mw = centre;
                r.delivered_lo_mw = centre - half;
                r.delivered_hi_mw = centre + half;
                r.delta_se_mw.resize(n);
                std::vector<double> values(s.replica_delta.size());
                for (std::size_t m = 0; m < n; ++m) {
                    for (std::size_t k = 0; k < values.size(); ++k)
                        values[k] = s.replica_delta[k][m];
                    r.delta_se_mw[m] = interval.standard_error(values);
                }
                r.potential_mw = window_potential_mw(steady, a, mi, direction_kind(spec.direction),
                                                     spec.start_min, spec.window_min);
                r.cold_share_base = s.base_episodes > 0 ? s.base_cold / s.base_episodes : 0.0;
                r.cold_share_event = s.event_episodes > 0 ? s.event_cold / s.event_episodes : 0.0;
                r.base_mw = s.base;
                r.event_mw = s.event;
                out.push_back(std::move(r));
            }
    return out;
}

}  // namespace ewhflex
