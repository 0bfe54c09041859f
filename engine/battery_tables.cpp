#include "battery_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "condition_kinds.hpp"
#include "csv_write.hpp"

namespace ewhflex {

std::string battery_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const AreaBattery& b : r.batteries)
        for (int h = 0; h < kernels::HOURS_PER_DAY; ++h) {
            const BatteryHour& v = b.value.hours[std::size_t(h)];
            const BatteryHour& lo = b.lo.hours[std::size_t(h)];
            const BatteryHour& hi = b.hi.hours[std::size_t(h)];
            const BatteryHour& rv = b.refined.hours[std::size_t(h)];
            const BatteryHour& rlo = b.refined_lo.hours[std::size_t(h)];
            const BatteryHour& rhi = b.refined_hi.hours[std::size_t(h)];
            out += fmt::format(
                "{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.8f},{:.6f},{:.6f},{:.6f},{:.6f},"
                "{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}",
                csv_cell(s.areas[b.area]), b.month, h, v.p_base_mw, v.u_up_mw, v.u_down_mw,
                v.e_up_mwh, v.e_down_mwh, b.value.alpha_per_h, lo.p_base_mw, hi.p_base_mw,
                lo.u_up_mw, hi.u_up_mw, lo.u_down_mw, hi.u_down_mw, lo.e_up_mwh, hi.e_up_mwh,
                lo.e_down_mwh, hi.e_down_mwh);
            out += fmt::format(
                ",{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
                "{:.6f}\n",
                rv.u_up_mw, rv.u_down_mw, rv.e_up_mwh, rv.e_down_mwh, rlo.u_up_mw, rhi.u_up_mw,
                rlo.u_down_mw, rhi.u_down_mw, rlo.e_up_mwh, rhi.e_up_mwh, rlo.e_down_mwh,
                rhi.e_down_mwh);
        }
    return out;
}

namespace {

// One battery's bids against the firm MW of the dispatches of one area, month, direction and
// window (every start and rebound cap).
struct CheckGroup {
    int dispatches = 0;
    int ratios = 0;  // dispatches with a firm MW above zero, whose ratio is defined
    double ratio_sum = 0.0;
    double min_ratio = INFINITY, max_ratio = -INFINITY;
    int over_promises = 0;  // battery above the firm MW's lower bound

    void add(const DispatchResult& d, double battery_mw);
    // ratios,mean_ratio,min_ratio,max_ratio,over_promise_share
    std::string ratio_cells() const;
};

// The bound an over-promise is judged against: the firm MW's lower bound, or the firm MW
// itself with a single replica (no interval).
double firm_bound_mw(const DispatchResult& d) {
    return std::isnan(d.firm_lo_mw) ? d.firm_mw : d.firm_lo_mw;
}

void CheckGroup::add(const DispatchResult& d, double battery_mw) {
    ++dispatches;
    if (battery_mw > firm_bound_mw(d)) ++over_promises;
    if (d.firm_mw <= 0.0) return;
    const double ratio = battery_mw / d.firm_mw;
    ++ratios;
    ratio_sum += ratio;
    min_ratio = std::min(min_ratio, ratio);
    max_ratio = std::max(max_ratio, ratio);
}

std::string CheckGroup::ratio_cells() const {
    // Without a firm MW above zero there is no ratio: nan, as a table cell reads.
    const bool any = ratios > 0;
    return fmt::format("{:.6f},{:.6f},{:.6f},{:.6f}", any ? ratio_sum / ratios : NAN,
                       any ? min_ratio : NAN, any ? max_ratio : NAN,
                       double(over_promises) / dispatches);
}

// The SPEC battery's group and the refined battery's of the same dispatches.
struct CheckGroups {
    CheckGroup spec, refined;
};

}  // namespace

std::string battery_check_rows(const Scenario& s, const ModelRun& r) {
    using Key = std::tuple<std::size_t, int, int, int>;  // area, month, direction, window
    std::map<Key, CheckGroups> groups;
    for (const DispatchResult& d : r.dispatches) {
        CheckGroups& g = groups[{d.area, d.month, int(d.spec.direction), d.spec.window_min}];
        g.spec.add(d, d.battery_mw);
        g.refined.add(d, d.battery_refined_mw);
    }
    std::string out;
    for (const auto& [key, g] : groups) {
        const auto [area, month, direction, window] = key;
        out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_cell(s.areas[area]), month,
                           DIRECTION_KINDS[std::size_t(direction)].name, window, g.spec.dispatches,
                           g.spec.ratios, g.spec.ratio_cells(), g.refined.ratio_cells());
    }
    return out;
}

}  // namespace ewhflex
