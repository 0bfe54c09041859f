#include "event_tables.hpp"

#include "condition_kinds.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "table_columns.hpp"

namespace ewhflex {
namespace {

struct EventRow {
    const Scenario& s;
    const EventResult& e;
};

// One minute since an event's start τ.
struct EventMinuteRow {
    const Scenario& s;
    const EventResult& e;
    std::size_t minute;
};

// The columns that name an event, in front of both tables.
template <class R>
Columns<R> event_key_columns() {
    return {
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.e.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.e.month; }),
        key_label<R>("direction",
                     [](const R& r) { return direction_kind(r.e.spec.direction).name; }),
        key_integer<R>("start_min", "min", [](const R& r) { return r.e.spec.start_min; }),
        key_integer<R>("window_min", "min", [](const R& r) { return r.e.spec.window_min; }),
    };
}

const Columns<EventRow>& event_columns() {
    using R = EventRow;
    static const Columns<R> columns = [] {
        Columns<R> c = event_key_columns<R>();
        c.insert(
            c.end(),
            {
                fixed6<R>("potential_mw", "MW", [](const R& r) { return r.e.potential_mw; }),
                fixed6<R>("delivered_mw", "MW", [](const R& r) { return r.e.delivered_mw; }),
                fixed6<R>("delivered_lo_mw", "MW", [](const R& r) { return r.e.delivered_lo_mw; }),
                fixed6<R>("delivered_hi_mw", "MW", [](const R& r) { return r.e.delivered_hi_mw; }),
                fixed6<R>("delivered_mean_mw", "MW",
                          [](const R& r) { return r.e.delivered_mean_mw; }),
                fixed6<R>("window_energy_mwh", "MWh",
                          [](const R& r) { return r.e.window_energy_mwh; }),
                fixed6<R>("rebound_peak_mw", "MW", [](const R& r) { return r.e.rebound_peak_mw; }),
                fixed6<R>("rebound_energy_mwh", "MWh",
                          [](const R& r) { return r.e.rebound_energy_mwh; }),
                integer<R>("recovery_min", "min", [](const R& r) { return r.e.recovery_min; }),
                fixed6<R>("net_energy_mwh", "MWh", [](const R& r) { return r.e.net_energy_mwh; }),
                fixed6<R>("cold_share_base", "1", [](const R& r) { return r.e.cold_share_base; }),
                fixed6<R>("cold_share_event", "1", [](const R& r) { return r.e.cold_share_event; }),
                fixed6<R>("delivered_corrected_mw", "MW",
                          [](const R& r) { return r.e.delivered_corrected_mw; }),
            });
        return c;
    }();
    return columns;
}

const Columns<EventMinuteRow>& activation_columns() {
    using R = EventMinuteRow;
    static const Columns<R> columns = [] {
        Columns<R> c = event_key_columns<R>();
        c.insert(c.end(),
                 {
                     key_integer<R>("minute", "min", [](const R& r) { return r.minute; }),
                     fixed6<R>("base_mw", "MW", [](const R& r) { return r.e.base_mw[r.minute]; }),
                     fixed6<R>("event_mw", "MW", [](const R& r) { return r.e.event_mw[r.minute]; }),
                     fixed6<R>(
                         "delta_mw", "MW",
                         [](const R& r) { return r.e.event_mw[r.minute] - r.e.base_mw[r.minute]; }),
                     fixed6<R>("delta_se_mw", "MW",
                               [](const R& r) { return r.e.delta_se_mw[r.minute]; }),
                 });
        return c;
    }();
    return columns;
}

}  // namespace

const std::vector<ColumnInfo>& events_column_infos() {
    return declared_infos<event_columns>();
}
const std::vector<ColumnInfo>& activation_column_infos() {
    return declared_infos<activation_columns>();
}

std::string events_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const EventResult& e : r.events) append_row(out, event_columns(), EventRow{s, e});
    return out;
}

std::string activation_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const EventResult& e : r.events)
        for (std::size_t m = 0; m < e.base_mw.size(); ++m)
            append_row(out, activation_columns(), EventMinuteRow{s, e, m});
    return out;
}

}  // namespace ewhflex
