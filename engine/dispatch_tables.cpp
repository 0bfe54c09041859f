#include "dispatch_tables.hpp"

#include <fmt/format.h>

#include "condition_kinds.hpp"
#include "csv_write.hpp"

namespace ewhflex {
namespace {

// The columns that name a dispatch; an empty rebound_cap is free release.
std::string dispatch_key(const Scenario& s, const DispatchResult& d) {
    return fmt::format(
        "{},{},{},{},{},{}", csv_cell(s.areas[d.area]), d.month,
        direction_kind(d.spec.direction).name, d.spec.start_min, d.spec.window_min,
        d.spec.rebound_cap < 0.0 ? std::string() : fmt::format("{}", d.spec.rebound_cap));
}

}  // namespace

std::string dispatch_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const DispatchResult& d : r.dispatches)
        out += fmt::format(
            "{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.6f},{:.6f},{:.6f},{:.6f},"
            "{},{:.6f},{},{},{:.6f},{:.6f}\n",
            dispatch_key(s, d), d.firm_mw, d.firm_lo_mw, d.firm_hi_mw, d.open_loop_mw,
            d.potential_mw, d.rebound_peak_mw, d.rebound_energy_mwh, d.recovery_min,
            d.net_energy_mwh, d.stored_mwh_at_horizon, d.cold_share_base, d.cold_share_dispatch,
            d.spec.horizon_min, d.replica_mean_mw, d.measured_day, d.candidate_passes, d.battery_mw,
            d.battery_refined_mw);
    return out;
}

std::string dispatch_minute_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const DispatchResult& d : r.dispatches) {
        const std::string key = dispatch_key(s, d);
        for (std::size_t m = 0; m < d.base_mw.size(); ++m)
            out += fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f}\n", key, m, d.base_mw[m],
                               d.dispatched_mw[m], d.dispatched_mw[m] - d.base_mw[m],
                               d.delta_se_mw[m]);
    }
    return out;
}

std::string product_rows(const Scenario& s, const Inputs& in, const ModelRun& r) {
    std::string out;
    for (const ProductResult& p : r.products)
        out += fmt::format("{},{},{},{},{:.6f},{:.6f},{},{},{:.6f}\n", csv_cell(s.areas[p.area]),
                           p.month, csv_cell(in.products[p.product].name),
                           direction_kind(p.direction).name, p.qualified_mw, p.firm_lo_mw,
                           p.binding_start_min, p.criterion, p.rebound_peak_mw);
    return out;
}

}  // namespace ewhflex
