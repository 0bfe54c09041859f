#include "dispatch_tables.hpp"

#include <cmath>

#include "condition_kinds.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "table_columns.hpp"

namespace ewhflex {
namespace {

struct DispatchRow {
    const Scenario& s;
    const DispatchResult& d;
};

// One minute since a dispatch's start τ.
struct DispatchMinuteRow {
    const Scenario& s;
    const DispatchResult& d;
    std::size_t minute;
};

struct ProductRow {
    const Scenario& s;
    const Inputs& in;
    const ProductResult& p;
};

// The columns that name a dispatch, in front of both of its tables; an empty rebound_cap is
// free release.
template <class R>
Columns<R> dispatch_key_columns() {
    return {
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.d.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.d.month; }),
        key_label<R>("direction",
                     [](const R& r) { return direction_kind(r.d.spec.direction).name; }),
        key_integer<R>("start_min", "min", [](const R& r) { return r.d.spec.start_min; }),
        key_integer<R>("window_min", "min", [](const R& r) { return r.d.spec.window_min; }),
        key_optional<R>(
            "rebound_cap", "1",
            [](const R& r) { return r.d.spec.rebound_cap < 0.0 ? NAN : r.d.spec.rebound_cap; }),
    };
}

const Columns<DispatchRow>& dispatch_columns() {
    using R = DispatchRow;
    static const Columns<R> columns = [] {
        Columns<R> c = dispatch_key_columns<R>();
        c.insert(
            c.end(),
            {
                fixed6<R>("firm_mw", "MW", [](const R& r) { return r.d.firm_mw; }),
                fixed6<R>("firm_lo_mw", "MW", [](const R& r) { return r.d.firm_lo_mw; }),
                fixed6<R>("firm_hi_mw", "MW", [](const R& r) { return r.d.firm_hi_mw; }),
                fixed6<R>("open_loop_mw", "MW", [](const R& r) { return r.d.open_loop_mw; }),
                fixed6<R>("potential_mw", "MW", [](const R& r) { return r.d.potential_mw; }),
                fixed6<R>("rebound_peak_mw", "MW", [](const R& r) { return r.d.rebound_peak_mw; }),
                fixed6<R>("rebound_energy_mwh", "MWh",
                          [](const R& r) { return r.d.rebound_energy_mwh; }),
                integer<R>("recovery_min", "min", [](const R& r) { return r.d.recovery_min; }),
                fixed6<R>("net_energy_mwh", "MWh", [](const R& r) { return r.d.net_energy_mwh; }),
                fixed6<R>("stored_mwh_at_horizon", "MWh",
                          [](const R& r) { return r.d.stored_mwh_at_horizon; }),
                fixed6<R>("cold_share_base", "1", [](const R& r) { return r.d.cold_share_base; }),
                fixed6<R>("cold_share_dispatch", "1",
                          [](const R& r) { return r.d.cold_share_dispatch; }),
                integer<R>("horizon_min", "min", [](const R& r) { return r.d.spec.horizon_min; }),
                fixed6<R>("firm_replica_mean_mw", "MW",
                          [](const R& r) { return r.d.replica_mean_mw; }),
                integer<R>("measured_day", "d", [](const R& r) { return r.d.measured_day; }),
                integer<R>("candidate_passes", "1",
                           [](const R& r) { return r.d.candidate_passes; }),
                fixed6<R>("battery_mw", "MW", [](const R& r) { return r.d.battery_mw; }),
                fixed6<R>("battery_refined_mw", "MW",
                          [](const R& r) { return r.d.battery_refined_mw; }),
            });
        return c;
    }();
    return columns;
}

const Columns<DispatchMinuteRow>& dispatch_minute_columns() {
    using R = DispatchMinuteRow;
    static const Columns<R> columns = [] {
        Columns<R> c = dispatch_key_columns<R>();
        c.insert(c.end(),
                 {
                     key_integer<R>("minute", "min", [](const R& r) { return r.minute; }),
                     fixed6<R>("base_mw", "MW", [](const R& r) { return r.d.base_mw[r.minute]; }),
                     fixed6<R>("dispatched_mw", "MW",
                               [](const R& r) { return r.d.dispatched_mw[r.minute]; }),
                     fixed6<R>("delta_mw", "MW",
                               [](const R& r) {
                                   return r.d.dispatched_mw[r.minute] - r.d.base_mw[r.minute];
                               }),
                     fixed6<R>("delta_se_mw", "MW",
                               [](const R& r) { return r.d.delta_se_mw[r.minute]; }),
                 });
        return c;
    }();
    return columns;
}

const Columns<ProductRow>& product_columns() {
    using R = ProductRow;
    static const Columns<R> columns{
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.p.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.p.month; }),
        key_label<R>("product", [](const R& r) { return r.in.products[r.p.product].name; }),
        key_label<R>("direction", [](const R& r) { return direction_kind(r.p.direction).name; }),
        fixed6<R>("qualified_mw", "MW", [](const R& r) { return r.p.qualified_mw; }),
        fixed6<R>("firm_lo_mw", "MW", [](const R& r) { return r.p.firm_lo_mw; }),
        integer<R>("binding_start_min", "min", [](const R& r) { return r.p.binding_start_min; }),
        label<R>("criterion", [](const R& r) { return r.p.criterion; }),
        fixed6<R>("rebound_peak_mw", "MW", [](const R& r) { return r.p.rebound_peak_mw; }),
    };
    return columns;
}

}  // namespace

const std::vector<ColumnInfo>& dispatch_column_infos() {
    return declared_infos<dispatch_columns>();
}
const std::vector<ColumnInfo>& dispatch_minutes_column_infos() {
    return declared_infos<dispatch_minute_columns>();
}
const std::vector<ColumnInfo>& products_column_infos() {
    return declared_infos<product_columns>();
}

std::string dispatch_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const DispatchResult& d : r.dispatches)
        append_row(out, dispatch_columns(), DispatchRow{s, d});
    return out;
}

std::string dispatch_minute_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const DispatchResult& d : r.dispatches)
        for (std::size_t m = 0; m < d.base_mw.size(); ++m)
            append_row(out, dispatch_minute_columns(), DispatchMinuteRow{s, d, m});
    return out;
}

std::string product_rows(const Scenario& s, const Inputs& in, const ModelRun& r) {
    std::string out;
    for (const ProductResult& p : r.products)
        append_row(out, product_columns(), ProductRow{s, in, p});
    return out;
}

}  // namespace ewhflex
