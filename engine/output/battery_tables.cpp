#include "battery_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "condition_kinds.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "table_columns.hpp"

namespace ewhflex {

namespace {

// One hour of an area's battery in one month.
struct BatteryRow {
    const Scenario& s;
    const AreaBattery& b;
    int hour;

    const BatteryHour& value() const { return b.value.hours[std::size_t(hour)]; }
    const BatteryHour& lo() const { return b.lo.hours[std::size_t(hour)]; }
    const BatteryHour& hi() const { return b.hi.hours[std::size_t(hour)]; }
    const BatteryHour& refined() const { return b.refined.hours[std::size_t(hour)]; }
    const BatteryHour& refined_lo() const { return b.refined_lo.hours[std::size_t(hour)]; }
    const BatteryHour& refined_hi() const { return b.refined_hi.hours[std::size_t(hour)]; }
};

const Columns<BatteryRow>& battery_columns() {
    using R = BatteryRow;
    static const Columns<R> columns{
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.b.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.b.month; }),
        key_integer<R>("hour", "h", [](const R& r) { return r.hour; }),
        fixed6<R>("p_base_mw", "MW", [](const R& r) { return r.value().p_base_mw; }),
        fixed6<R>("u_up_mw", "MW", [](const R& r) { return r.value().u_up_mw; }),
        fixed6<R>("u_down_mw", "MW", [](const R& r) { return r.value().u_down_mw; }),
        fixed6<R>("e_up_mwh", "MWh", [](const R& r) { return r.value().e_up_mwh; }),
        fixed6<R>("e_down_mwh", "MWh", [](const R& r) { return r.value().e_down_mwh; }),
        // A leakage rate of order 1e-2 per hour: two more decimals than the MW figures.
        fixed<R>("alpha_per_h", "1/h", 8, [](const R& r) { return r.b.value.alpha_per_h; }),
        fixed6<R>("p_base_lo_mw", "MW", [](const R& r) { return r.lo().p_base_mw; }),
        fixed6<R>("p_base_hi_mw", "MW", [](const R& r) { return r.hi().p_base_mw; }),
        fixed6<R>("u_up_lo_mw", "MW", [](const R& r) { return r.lo().u_up_mw; }),
        fixed6<R>("u_up_hi_mw", "MW", [](const R& r) { return r.hi().u_up_mw; }),
        fixed6<R>("u_down_lo_mw", "MW", [](const R& r) { return r.lo().u_down_mw; }),
        fixed6<R>("u_down_hi_mw", "MW", [](const R& r) { return r.hi().u_down_mw; }),
        fixed6<R>("e_up_lo_mwh", "MWh", [](const R& r) { return r.lo().e_up_mwh; }),
        fixed6<R>("e_up_hi_mwh", "MWh", [](const R& r) { return r.hi().e_up_mwh; }),
        fixed6<R>("e_down_lo_mwh", "MWh", [](const R& r) { return r.lo().e_down_mwh; }),
        fixed6<R>("e_down_hi_mwh", "MWh", [](const R& r) { return r.hi().e_down_mwh; }),
        // The refined battery (docs/model.md §22), after the SPEC columns.
        fixed6<R>("u_up_refined_mw", "MW", [](const R& r) { return r.refined().u_up_mw; }),
        fixed6<R>("u_down_refined_mw", "MW", [](const R& r) { return r.refined().u_down_mw; }),
        fixed6<R>("e_up_refined_mwh", "MWh", [](const R& r) { return r.refined().e_up_mwh; }),
        fixed6<R>("e_down_refined_mwh", "MWh", [](const R& r) { return r.refined().e_down_mwh; }),
        fixed6<R>("u_up_refined_lo_mw", "MW", [](const R& r) { return r.refined_lo().u_up_mw; }),
        fixed6<R>("u_up_refined_hi_mw", "MW", [](const R& r) { return r.refined_hi().u_up_mw; }),
        fixed6<R>("u_down_refined_lo_mw", "MW",
                  [](const R& r) { return r.refined_lo().u_down_mw; }),
        fixed6<R>("u_down_refined_hi_mw", "MW",
                  [](const R& r) { return r.refined_hi().u_down_mw; }),
        fixed6<R>("e_up_refined_lo_mwh", "MWh", [](const R& r) { return r.refined_lo().e_up_mwh; }),
        fixed6<R>("e_up_refined_hi_mwh", "MWh", [](const R& r) { return r.refined_hi().e_up_mwh; }),
        fixed6<R>("e_down_refined_lo_mwh", "MWh",
                  [](const R& r) { return r.refined_lo().e_down_mwh; }),
        fixed6<R>("e_down_refined_hi_mwh", "MWh",
                  [](const R& r) { return r.refined_hi().e_down_mwh; }),
    };
    return columns;
}

}  // namespace

std::string battery_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const AreaBattery& b : r.batteries)
        for (int h = 0; h < kernels::HOURS_PER_DAY; ++h)
            append_row(out, battery_columns(), BatteryRow{s, b, h});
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
    // Without a firm MW above zero there is no ratio: nan, as a table cell reads.
    double ratio(double value) const { return ratios > 0 ? value : NAN; }
    double mean_ratio() const { return ratios > 0 ? ratio_sum / ratios : NAN; }
    double over_promise_share() const { return double(over_promises) / dispatches; }
};

// The SPEC battery's group and the refined battery's, of the same dispatches.
struct CheckGroups {
    CheckGroup spec, refined;
};

// One area, month, direction and window of the check.
struct CheckRow {
    const Scenario& s;
    std::size_t area;
    int month, direction, window_min;
    const CheckGroups& g;
};

const Columns<CheckRow>& check_columns() {
    using R = CheckRow;
    static const Columns<R> columns{
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.month; }),
        key_label<R>("direction",
                     [](const R& r) { return DIRECTION_KINDS[std::size_t(r.direction)].name; }),
        key_integer<R>("window_min", "min", [](const R& r) { return r.window_min; }),
        integer<R>("dispatches", "1", [](const R& r) { return r.g.spec.dispatches; }),
        integer<R>("ratios", "1", [](const R& r) { return r.g.spec.ratios; }),
        fixed6<R>("mean_ratio", "1", [](const R& r) { return r.g.spec.mean_ratio(); }),
        fixed6<R>("min_ratio", "1", [](const R& r) { return r.g.spec.ratio(r.g.spec.min_ratio); }),
        fixed6<R>("max_ratio", "1", [](const R& r) { return r.g.spec.ratio(r.g.spec.max_ratio); }),
        fixed6<R>("over_promise_share", "1",
                  [](const R& r) { return r.g.spec.over_promise_share(); }),
        fixed6<R>("refined_mean_ratio", "1", [](const R& r) { return r.g.refined.mean_ratio(); }),
        fixed6<R>("refined_min_ratio", "1",
                  [](const R& r) { return r.g.refined.ratio(r.g.refined.min_ratio); }),
        fixed6<R>("refined_max_ratio", "1",
                  [](const R& r) { return r.g.refined.ratio(r.g.refined.max_ratio); }),
        fixed6<R>("refined_over_promise_share", "1",
                  [](const R& r) { return r.g.refined.over_promise_share(); }),
    };
    return columns;
}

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

}  // namespace

const std::vector<ColumnInfo>& battery_column_infos() {
    return declared_infos<battery_columns>();
}
const std::vector<ColumnInfo>& battery_check_column_infos() {
    return declared_infos<check_columns>();
}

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
        append_row(out, check_columns(), CheckRow{s, area, month, direction, window, g});
    }
    return out;
}

}  // namespace ewhflex
