#include "dispatch_run.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "bid_search.hpp"
#include "cluster.hpp"
#include "condition_kinds.hpp"
#include "dispatch_assignment.hpp"
#include "dispatch_codec.hpp"
#include "dispatch_pass.hpp"
#include "event_results.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "simulation.hpp"
#include "type_fleet.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

// Heaters on per (replica, type, minute since the start) of a continuation from the cursor.
using Counts = std::vector<std::vector<std::vector<std::int64_t>>>;  // [type][replica][minute]

// The fleet's power per minute from counts per type (one replica's, or all summed).
std::vector<double> fleet_power_series(const ControlledFleet& f, const DispatchContext& c,
                                       std::size_t area, const Counts& counts, int replica,
                                       int length) {
    std::vector<double> out(std::size_t(length), 0.0);
    std::vector<std::int64_t> on(f.types.size());
    for (int t = 0; t < length; ++t) {
        std::size_t k = 0;
        for (std::size_t type = 0; type < c.types.size(); ++type) {
            if (c.nominal_mw(Eigen::Index(area), Eigen::Index(type)) <= 0.0) continue;
            std::int64_t n = 0;
            for (std::size_t r = 0; r < counts[type].size(); ++r)
                if (replica < 0 || int(r) == replica) n += counts[type][r][std::size_t(t)];
            on[k++] = n;
        }
        out[std::size_t(t)] = fleet_power_mw(f, on);
    }
    return out;
}

// A candidate of an earlier search of the same fleet, start and direction: the minutes its bid
// held (the window's, when it held through it) and the power limit of each minute it stepped.
// Until a window's end the controller acts alike whatever the window, so the candidate reads
// for any window (docs/model.md §20, "Probes shared by windows").
struct LoggedProbe {
    double bid;
    int held_minutes;
    std::vector<double> limit_mw;
};
using ProbeLog = std::vector<LoggedProbe>;

// A logged probe as it reads for a window of `window` minutes: held with its margin over the
// window's minutes, or failed after the minutes it held. The one reading of a candidate, for
// the pass that ran it and for the searches it seeds.
BidProbe probe_for_window(const LoggedProbe& p, int window) {
    if (p.held_minutes < window) return {p.bid, false, 0.0, p.held_minutes};
    const auto first = p.limit_mw.begin();
    return {p.bid, true, *std::min_element(first, first + window) - p.bid, 0};
}
std::vector<BidProbe> probes_for_window(const ProbeLog& log, int window) {
    std::vector<BidProbe> out;
    for (const LoggedProbe& p : log) out.push_back(probe_for_window(p, window));
    return out;
}

// What the dispatches of a unit in one direction pass on to the next (docs/model.md §20): every
// fleet's probes.
struct DirectionLog {
    ProbeLog whole;
    std::vector<ProbeLog> replicas;
};

// Where a replica's search starts: the mean of the replicas' firm MW before it, and the spread
// of its first pair, their relative standard deviation once two are known (1 % before).
struct ReplicaGuess {
    double mean = 0.0, spread = 0.01;
};
ReplicaGuess replica_guess(const std::vector<double>& before) {
    ReplicaGuess g;
    if (before.empty()) return g;
    for (double v : before) g.mean += v / double(before.size());
    if (before.size() < 2 || g.mean <= 0.0) return g;
    double squares = 0.0;
    for (double v : before) squares += (v - g.mean) * (v - g.mean);
    g.spread = std::sqrt(squares / double(before.size() - 1)) / g.mean;
    return g;
}

// The largest bid shown to hold through the window (docs/model.md §20): the bids of each
// candidate pass placed by BidSearch from what the pass before showed, from [0, hi) where hi is
// known not to hold and from the fleet's logged probes, to which the search's are added; the
// first pass's around `guess` when it is given (BidSearch). With `window_plan.keep_states`, the
// trace of the bid at the bracket's lower end with its states, when a pass of the search held it.
struct FirmBid {
    BidSearch search;
    std::optional<CandidateTrace> at_lo;  // with its states after the window
};
FirmBid firm_bid(const ControlledFleet& f, const PassPlan& window_plan, double hi,
                 const kernels::Kernel& kernel, double guess, double guess_spread, ProbeLog& log) {
    FirmBid firm{BidSearch(hi, window_plan.window, guess, guess_spread), std::nullopt};
    BidSearch& search = firm.search;
    search.seed(probes_for_window(log, window_plan.window));
    while (!search.done()) {
        std::vector<CandidateTrace> bids;
        for (double bid : search.next_bids()) bids.push_back(CandidateTrace::at(bid));
        std::vector<BidProbe> probes;
        std::vector<CandidateTrace> traces = run_pass(f, window_plan, bids, true, kernel);
        for (const CandidateTrace& t : traces) {
            log.push_back({t.bid, t.failed_at < 0 ? window_plan.window : t.failed_at, t.limit_mw});
            probes.push_back(probe_for_window(log.back(), window_plan.window));
        }
        search.record(probes);
        for (CandidateTrace& t : traces)
            if (!t.state.empty() && t.bid == search.lo()) firm.at_lo = std::move(t);
    }
    return firm;
}

// The bracket's upper end: just above the power limit at the start (no larger bid can be met
// in the first minute).
double first_upper_end(const ControlledFleet& f, const PassPlan& plan,
                       const kernels::Kernel& kernel) {
    PassPlan first = plan;
    first.length = 1;
    const std::vector<CandidateTrace> probe =
        run_pass(f, first, {CandidateTrace::at(0.0)}, true, kernel);
    return std::max(0.0, probe.front().limit_mw.front()) + 1e-6;
}

// Everything the dispatches of one start need, computed once per (month, day, start).
struct StartState {
    int length = 0;              // the longest dispatch's window + horizon
    Counts base;                 // base continuation
    std::map<int, Counts> held;  // per direction: the open-loop step of its longest window
};

StartState start_state(const DispatchContext& c, MonthFleets& m,
                       const std::vector<const DispatchSpec*>& at_start, int replicas) {
    StartState st;
    std::map<int, int> longest_window;
    for (const DispatchSpec* d : at_start) {
        st.length = std::max(st.length, d->length_min());
        int& w = longest_window[int(d->direction)];
        w = std::max(w, d->window_min);
    }
    for (std::size_t t = 0; t < m.fleets.size(); ++t)
        st.base.push_back(m.fleets[t].on_counts(*m.base[t], 0, st.length, replicas, c.kernel));
    for (const auto& [direction, window] : longest_window) {
        Counts& held = st.held[direction];
        for (std::size_t t = 0; t < m.fleets.size(); ++t) {
            const kernels::StepParams& p =
                Direction(direction) == Direction::Up ? *m.held_up[t] : *m.held_down[t];
            held.push_back(m.fleets[t].on_counts(p, window, window, replicas, c.kernel));
        }
    }
    return st;
}

// One dispatch of one area on one measured day, from what the unit's dispatches before it in
// the same direction showed, which it updates.
DispatchResult dispatch_one(const DispatchContext& c, const MonthFleets& m, const StartState& st,
                            std::size_t area, std::size_t mi, const DispatchSpec& spec,
                            DirectionLog& log) {
    const Scenario& s = c.scenario;
    const int replicas = replicas_used(s.run());
    const std::vector<long> replica_n = replica_heaters(s.run().heaters, replicas);
    const int sign = direction_kind(spec.direction).sign;
    const ControlledFleet whole = area_fleet(c, m, area, mi, -1, s.run().heaters);
    const std::vector<double> base = fleet_power_series(whole, c, area, st.base, -1, st.length);
    PassPlan plan{sign, spec.window_min, spec.window_min, spec.rebound_cap, base, c.cancel};

    DispatchResult r;
    r.area = area;
    r.month = s.run().months[mi];
    r.spec = spec;

    // The replicas' sub-fleets first, each dispatched alone with its own search: their firm MW
    // give the interval, and each search starts around the mean of those before it. The whole
    // fleet's search then starts with a pair of bids that closes its bracket around the mean of
    // them all (docs/model.md §20), which at N = 10^5 often lies within the tolerance of b*.
    struct SubFleet {
        ControlledFleet fleet;
        std::vector<double> base;
    };
    auto sub_fleet = [&](int rep) {
        SubFleet f{area_fleet(c, m, area, mi, rep, replica_n[std::size_t(rep)]), {}};
        f.base = fleet_power_series(f.fleet, c, area, st.base, rep, st.length);
        return f;
    };
    for (int rep = 0; rep < replicas; ++rep) {
        const SubFleet part = sub_fleet(rep);
        const PassPlan part_plan{sign,      spec.window_min, spec.window_min, spec.rebound_cap,
                                 part.base, c.cancel};
        const ReplicaGuess guess = replica_guess(r.replica_firm_mw);
        const FirmBid g =
            firm_bid(part.fleet, part_plan, first_upper_end(part.fleet, part_plan, c.kernel),
                     c.kernel, guess.mean, guess.spread, log.replicas[std::size_t(rep)]);
        r.replica_firm_mw.push_back(g.search.lo());
    }

    // mean(G_r): the whole fleet's guess, and reported (replicas pool less, so it runs low).
    r.replica_mean_mw = replica_guess(r.replica_firm_mw).mean;
    // Under free release the firm bid's pass of the search is continued through the horizon
    // below, rather than its window stepped again; a rebound cap controls the horizon too.
    PassPlan search_plan = plan;
    search_plan.keep_states = spec.rebound_cap < 0.0;
    FirmBid firm = firm_bid(whole, search_plan, first_upper_end(whole, plan, c.kernel), c.kernel,
                            r.replica_mean_mw, 0.0, log.whole);
    r.firm_mw = firm.search.lo();
    r.candidate_passes = firm.search.passes();

    // The firm bid through the window and the release, beside the base itself.
    plan.length = spec.length_min();
    const std::vector<CandidateTrace> final_pass =
        run_pass(whole, plan,
                 {CandidateTrace::base(),
                  firm.at_lo ? std::move(*firm.at_lo) : CandidateTrace::at(r.firm_mw)},
                 false, c.kernel);
    const CandidateTrace& b = final_pass[0];
    const CandidateTrace& d = final_pass[1];
    r.base_mw.assign(base.begin(), base.begin() + spec.length_min());
    r.dispatched_mw = d.power_mw;
    std::vector<double> delta(r.base_mw.size());
    for (std::size_t t = 0; t < delta.size(); ++t) delta[t] = r.dispatched_mw[t] - r.base_mw[t];
    EventResult metrics;
    event_metrics({spec.direction, spec.start_min, spec.window_min, spec.horizon_min}, delta,
                  metrics);
    r.rebound_peak_mw = metrics.rebound_peak_mw;
    r.rebound_energy_mwh = metrics.rebound_energy_mwh;
    r.recovery_min = metrics.recovery_min;
    r.net_energy_mwh = metrics.net_energy_mwh;
    r.stored_mwh_at_horizon = d.heat_mwh - b.heat_mwh;
    r.cold_share_base = b.episodes > 0 ? b.cold_episodes / b.episodes : 0.0;
    r.cold_share_dispatch = d.episodes > 0 ? d.cold_episodes / d.episodes : 0.0;

    // The open-loop step of the same start and window: min over the window of s * delta.
    // A shorter window's step is the longest's until its release.
    const std::vector<double> stepped =
        fleet_power_series(whole, c, area, st.held.at(int(spec.direction)), -1, spec.window_min);
    r.open_loop_mw = std::numeric_limits<double>::infinity();
    for (int t = 0; t < spec.window_min; ++t)
        r.open_loop_mw =
            std::min(r.open_loop_mw, sign * (stepped[std::size_t(t)] - base[std::size_t(t)]));

    // Each replica's deviation at the whole fleet's firm bid, for its standard error.
    std::vector<std::vector<double>> replica_delta;
    for (int rep = 0; rep < replicas; ++rep) {
        const SubFleet part = sub_fleet(rep);
        const PassPlan part_plan{sign,      spec.window_min, spec.length_min(), spec.rebound_cap,
                                 part.base, c.cancel};
        const CandidateTrace at_firm =
            run_pass(part.fleet, part_plan, {CandidateTrace::at(r.firm_mw)}, false, c.kernel)[0];
        std::vector<double> dev(r.base_mw.size());
        for (std::size_t t = 0; t < dev.size(); ++t) dev[t] = at_firm.power_mw[t] - part.base[t];
        replica_delta.push_back(std::move(dev));
    }
    const Interval interval(replicas);
    const double half = interval.half_width(r.replica_firm_mw);
    r.firm_lo_mw = r.firm_mw - half;
    r.firm_hi_mw = r.firm_mw + half;
    r.delta_se_mw.resize(r.base_mw.size());
    std::vector<double> values(std::size_t(replicas), 0.0);
    for (std::size_t t = 0; t < r.delta_se_mw.size(); ++t) {
        for (std::size_t k = 0; k < values.size(); ++k) values[k] = replica_delta[k][t];
        r.delta_se_mw[t] = interval.standard_error(values);
    }
    return r;
}

}  // namespace

MonthFleets month_fleets(const DispatchContext& c, std::size_t mi, int day) {
    const Scenario& s = c.scenario;
    const int month = s.run().months[mi];
    MonthFleets m;
    for (const SubaggregateType& type : c.types) {
        const EwhClass& cls = c.inputs.classes[type.ewh_class];
        const SetPoints& sp = c.set_points.at(type.ewh_class, mi);
        const HourlyProfile& ambient = c.inputs.ambient_c.at(c.inputs.zones[type.zone])[month - 1];
        const double cold = c.inputs.cold_water_c[month - 1];
        auto params = [&](double setpoint) {
            m.params.push_back(make_step_params(s, cls, cold, ambient, setpoint));
            return &m.params.back();
        };
        const kernels::StepParams* base = params(sp.base_c);
        m.base.push_back(base);
        m.held_up.push_back(sp.max_c == sp.base_c ? base : params(sp.max_c));
        // A min-OC clamped to the base is the base (docs/model.md §8): its step deviates by 0.
        m.held_down.push_back(sp.min_c == sp.base_c ? base : params(sp.min_c));
        m.fleets.emplace_back(s, c.draws, type.type_id, *base, day, c.kernel, c.cancel);
    }
    return m;
}

// The controlled fleet of one area (every type it holds) or of one replica's sub-fleet.
ControlledFleet area_fleet(const DispatchContext& c, const MonthFleets& m, std::size_t area,
                           std::size_t mi, int replica, long heaters) {
    const Scenario& s = c.scenario;
    ControlledFleet f;
    f.replica = replica;
    for (std::size_t t = 0; t < c.types.size(); ++t) {
        const double nominal = c.nominal_mw(Eigen::Index(area), Eigen::Index(t));
        if (nominal <= 0.0) continue;
        const EwhClass& cls = c.inputs.classes[c.types[t].ewh_class];
        const SetPoints& sp = c.set_points.at(c.types[t].ewh_class, mi);
        const double weight = nominal / double(heaters);
        const double heater_mw = cls.power_w * 1e-6;
        // rho V S_w in J/degC per real heater, as MWh/degC for the heaters one stands for.
        const double capacity_j_c =
            s.water().water_density * cls.capacity_l * s.water().water_specific_heat;
        const SwitchLimits limits = switch_limits(s, sp);
        f.types.push_back({&m.fleets[t], weight, heater_mw,
                           weight / heater_mw * capacity_j_c / 3.6e9, limits.theta_max,
                           limits.theta_lo});
    }
    return f;
}

namespace {

// Every dispatch of one unit: one area's at one start, appended to `out` in spec order (the
// rank's results, `total` when complete). They are computed direction by direction, the longest
// window first, each from what those before it in its direction showed (DirectionLog): the
// probes of a longer window bracket a shorter one's b* from both sides (docs/model.md §20).
void dispatch_unit(const DispatchContext& c, const MonthFleets& m, const StartState& st,
                   const DispatchUnit& u, const std::vector<DispatchSpec>& specs, int total,
                   std::vector<DispatchResult>& out) {
    std::vector<std::size_t> order(u.specs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const DispatchSpec &x = specs[u.specs[a]], &y = specs[u.specs[b]];
        if (x.direction != y.direction) return int(x.direction) < int(y.direction);
        return x.window_min > y.window_min;
    });
    const std::size_t replicas = std::size_t(replicas_used(c.scenario.run()));
    std::map<int, DirectionLog> logs;
    std::vector<DispatchResult> results(u.specs.size());
    int done = int(out.size());
    for (std::size_t k : order) {
        const DispatchSpec& spec = specs[u.specs[k]];
        const auto [entry, fresh] = logs.try_emplace(int(spec.direction));
        DirectionLog& log = entry->second;
        if (fresh) log.replicas.resize(replicas);
        results[k] = dispatch_one(c, m, st, u.area, u.month_index, spec, log);
        results[k].measured_day = u.day;
        if (c.on_done) c.on_done(++done, total);
    }
    for (DispatchResult& r : results) out.push_back(std::move(r));
}

// This rank's units in order, their results in unit order. The fleets of a (month, day) are
// built when its first unit of the rank comes, and stepped forward through the rank's starts.
std::vector<DispatchResult> rank_dispatches(const DispatchContext& c,
                                            const std::vector<DispatchSpec>& specs,
                                            const std::vector<DispatchUnit>& units,
                                            const std::vector<int>& owners) {
    const int replicas = replicas_used(c.scenario.run());
    int total = 0;
    for (std::size_t u = 0; u < units.size(); ++u)
        if (owners[u] == c.rank) total += int(units[u].specs.size());
    std::vector<DispatchResult> out;
    std::optional<MonthFleets> m;
    std::optional<StartState> st;
    const DispatchUnit* previous = nullptr;
    for (std::size_t ui = 0; ui < units.size(); ++ui) {
        if (owners[ui] != c.rank) continue;
        const DispatchUnit& u = units[ui];
        if (!previous || previous->month_index != u.month_index || previous->day != u.day) {
            st.reset();
            m.reset();  // one (month, day)'s fleets at a time
            m.emplace(month_fleets(c, u.month_index, u.day));
        }
        if (!st || previous->start_min != u.start_min) {
            for (TypeFleet& f : m->fleets) f.advance_to(u.start_min, c.kernel);
            std::vector<const DispatchSpec*> at_start;
            for (std::size_t i : u.specs) at_start.push_back(&specs[i]);
            st.emplace(start_state(c, *m, at_start, replicas));
        }
        previous = &u;
        dispatch_unit(c, *m, *st, u, specs, total, out);
    }
    return out;
}

// Every rank's results on rank 0, in each rank's unit order (the others get an empty list).
std::vector<std::vector<DispatchResult>> gather_results(const DispatchContext& c,
                                                        std::vector<DispatchResult> mine) {
    std::vector<std::vector<DispatchResult>> all;
    if (c.ranks == 1) {
        all.push_back(std::move(mine));
        return all;
    }
    std::vector<std::byte> bytes;
    for (const DispatchResult& r : mine) append_dispatch_result(r, bytes);
    const std::vector<std::vector<std::byte>> received = cluster::gather_to_root(bytes);
    for (const std::vector<std::byte>& b : received) {
        std::vector<DispatchResult>& results = all.emplace_back();
        for (std::size_t at = 0; at < b.size();) results.push_back(read_dispatch_result(b, at));
    }
    return all;
}

}  // namespace

std::vector<DispatchResult> run_dispatches(const DispatchContext& c,
                                           const std::vector<DispatchSpec>& specs) {
    const Scenario& s = c.scenario;
    const std::vector<DispatchUnit> units = dispatch_units(s.run(), specs);
    std::vector<std::int64_t> costs;
    for (const DispatchUnit& u : units) costs.push_back(u.cost);
    const std::vector<int> owners = unit_owners(costs, c.ranks);
    std::vector<std::vector<DispatchResult>> results =
        gather_results(c, rank_dispatches(c, specs, units, owners));
    if (c.rank != 0) return {};

    // The units in the standalone order, each rank's results taken in turn: every slot sees
    // its measured days in order and keeps the first day of the smallest firm MW, as a
    // single process does.
    const std::size_t months = s.run().months.size();
    std::vector<DispatchResult> out(s.run().areas.size() * months * specs.size());
    std::vector<bool> filled(out.size(), false);
    std::vector<std::size_t> next(results.size(), 0);
    for (std::size_t ui = 0; ui < units.size(); ++ui) {
        const DispatchUnit& u = units[ui];
        const std::size_t rank = std::size_t(owners[ui]);
        for (std::size_t i : u.specs) {
            if (next[rank] >= results[rank].size())
                throw std::logic_error("run_dispatches: rank " + std::to_string(rank) + " sent " +
                                       std::to_string(results[rank].size()) +
                                       " dispatch results, fewer than its units hold");
            DispatchResult& r = results[rank][next[rank]++];
            if (r.area != u.area || r.month != s.run().months[u.month_index] ||
                r.measured_day != u.day || !(r.spec == specs[i]))
                throw std::logic_error(
                    "run_dispatches: rank " + std::to_string(rank) + " result " +
                    std::to_string(next[rank] - 1) + " is area " + std::to_string(r.area) +
                    ", month " + std::to_string(r.month) + ", day " +
                    std::to_string(r.measured_day) + ", start " + std::to_string(r.spec.start_min) +
                    "; expected area " + std::to_string(u.area) + ", month " +
                    std::to_string(s.run().months[u.month_index]) + ", day " +
                    std::to_string(u.day) + ", start " + std::to_string(u.start_min));
            const std::size_t index = (u.area * months + u.month_index) * specs.size() + i;
            if (!filled[index] || r.firm_mw < out[index].firm_mw) out[index] = std::move(r);
            filled[index] = true;
        }
    }
    for (std::size_t rank = 0; rank < results.size(); ++rank)
        if (next[rank] != results[rank].size())
            throw std::logic_error("run_dispatches: rank " + std::to_string(rank) + " sent " +
                                   std::to_string(results[rank].size()) +
                                   " dispatch results, its units hold " +
                                   std::to_string(next[rank]));
    return out;
}

double firm_lower_bound(const DispatchResult& d, double confidence) {
    const std::size_t n = d.replica_firm_mw.size();
    if (n < 2) return std::numeric_limits<double>::quiet_NaN();
    const double se = Interval(int(n)).standard_error(d.replica_firm_mw);
    const double t =
        boost::math::quantile(boost::math::students_t(double(n - 1)), 0.5 + confidence / 2.0);
    return d.firm_mw - t * se;
}

}  // namespace ewhflex
