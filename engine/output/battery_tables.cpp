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
            out += fmt::format(
                "{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.8f},{:.6f},{:.6f},{:.6f},{:.6f},"
                "{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n",
                csv_cell(s.areas[b.area]), b.month, h, v.p_base_mw, v.u_up_mw, v.u_down_mw,
                v.e_up_mwh, v.e_down_mwh, b.value.alpha_per_h, lo.p_base_mw, hi.p_base_mw,
                lo.u_up_mw, hi.u_up_mw, lo.u_down_mw, hi.u_down_mw, lo.e_up_mwh, hi.e_up_mwh,
                lo.e_down_mwh, hi.e_down_mwh);
        }
    return out;
}

namespace {

// The battery's bids against the firm MW of the dispatches of one area, month, direction and
// window (every start and rebound cap).
struct CheckGroup {
    int dispatches = 0;
    int ratios = 0;  // dispatches with a firm MW above zero, whose ratio is defined
    double ratio_sum = 0.0;
    double min_ratio = INFINITY, max_ratio = -INFINITY;
    int over_promises = 0;  // battery above the firm MW's lower bound
};

// The bound an over-promise is judged against: the firm MW's lower bound, or the firm MW
// itself with a single replica (no interval).
double firm_bound_mw(const DispatchResult& d) {
    return std::isnan(d.firm_lo_mw) ? d.firm_mw : d.firm_lo_mw;
}

}  // namespace

std::string battery_check_rows(const Scenario& s, const ModelRun& r) {
    using Key = std::tuple<std::size_t, int, int, int>;  // area, month, direction, window
    std::map<Key, CheckGroup> groups;
    for (const DispatchResult& d : r.dispatches) {
        CheckGroup& g = groups[{d.area, d.month, int(d.spec.direction), d.spec.window_min}];
        ++g.dispatches;
        if (d.battery_mw > firm_bound_mw(d)) ++g.over_promises;
        if (d.firm_mw <= 0.0) continue;
        const double ratio = d.battery_mw / d.firm_mw;
        ++g.ratios;
        g.ratio_sum += ratio;
        g.min_ratio = std::min(g.min_ratio, ratio);
        g.max_ratio = std::max(g.max_ratio, ratio);
    }
    std::string out;
    for (const auto& [key, g] : groups) {
        const auto [area, month, direction, window] = key;
        // Without a firm MW above zero there is no ratio: nan, as a table cell reads.
        const bool any = g.ratios > 0;
        out +=
            fmt::format("{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f}\n", csv_cell(s.areas[area]),
                        month, DIRECTION_KINDS[std::size_t(direction)].name, window, g.dispatches,
                        g.ratios, any ? g.ratio_sum / g.ratios : NAN, any ? g.min_ratio : NAN,
                        any ? g.max_ratio : NAN, double(g.over_promises) / g.dispatches);
    }
    return out;
}

}  // namespace ewhflex
