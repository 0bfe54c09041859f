#include "event_tables.hpp"

#include <fmt/format.h>

#include "condition_kinds.hpp"
#include "csv_write.hpp"

namespace ewhflex {

std::string events_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const EventResult& e : r.events)
        out += fmt::format(
            "{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.6f},"
            "{:.6f},{:.6f},{:.6f}\n",
            csv_cell(s.areas[e.area]), e.month, direction_kind(e.spec.direction).name,
            e.spec.start_min, e.spec.window_min, e.potential_mw, e.delivered_mw, e.delivered_lo_mw,
            e.delivered_hi_mw, e.delivered_mean_mw, e.window_energy_mwh, e.rebound_peak_mw,
            e.rebound_energy_mwh, e.recovery_min, e.net_energy_mwh, e.cold_share_base,
            e.cold_share_event, e.delivered_corrected_mw);
    return out;
}

std::string activation_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const EventResult& e : r.events) {
        const std::string key =
            fmt::format("{},{},{},{},{}", csv_cell(s.areas[e.area]), e.month,
                        direction_kind(e.spec.direction).name, e.spec.start_min, e.spec.window_min);
        for (std::size_t m = 0; m < e.base_mw.size(); ++m)
            out += fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f}\n", key, m, e.base_mw[m],
                               e.event_mw[m], e.event_mw[m] - e.base_mw[m], e.delta_se_mw[m]);
    }
    return out;
}

}  // namespace ewhflex
