#include "block_inputs.hpp"

#include <algorithm>

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

void sample_households(const Scenario& s, const BlockId& id, kernels::HouseholdBlock& hh,
                       kernels::ThermalBlock& initial) {
    hh = kernels::HouseholdBlock{};
    initial = kernels::ThermalBlock{};
    hh.active_heaters = id.active_heaters;
    const float delta = float(s.half_band_c());
    for (int i = 0; i < BLOCK_HEATERS; ++i) {
        // Padding lanes of a partial block get harmless values; nothing counts them.
        initial.hot_fraction[i] = 1.0f;
        if (i >= id.active_heaters) continue;
        const auto heater = std::uint32_t(id.first_heater + i);
        const PhiloxWords room =
            philox(id.seed, Stream::Household, id.type_id, heater, 0, HOUSEHOLD_SLOT_ROOM);
        const PhiloxWords state =
            philox(id.seed, Stream::Household, id.type_id, heater, 0, HOUSEHOLD_SLOT_STATE);
        hh.room_min_c[i] = float(s.room_min_c.lo) +
                           float(s.room_min_c.hi - s.room_min_c.lo) * uniform01(room[0]);
        hh.room_max_c[i] = float(s.room_max_c.lo) +
                           float(s.room_max_c.hi - s.room_max_c.lo) * uniform01(room[1]);
        hh.cooled[i] = uniform01_double(room[2]) < s.cooled_share ? 1.0f : 0.0f;
        initial.theta_c[i] = -delta + (2.0f * delta) * uniform01(room[3]);
        initial.on[i] = float(state[0] >> 31);
    }
}

FlowRows::FlowRows(int max_duration_min)
    : tail_rows_(max_duration_min),
      rows_(std::size_t(MINUTES_PER_DAY + max_duration_min) * BLOCK_HEATERS, 0.0f) {}

void FlowRows::add_day(const DrawModel& model, const BlockId& id, std::uint32_t day) {
    for (int i = 0; i < id.active_heaters; ++i) {
        float* column = rows_.data() + i;
        model.for_each_draw(id.seed, Stream::HeaterDraws, id.type_id,
                            std::uint32_t(id.first_heater + i), day, [&](const Draw& d) {
                                // Overlapping draws add (SPEC.md section 3).
                                for (int m = d.start_minute; m < d.start_minute + d.duration_min;
                                     ++m)
                                    column[m * BLOCK_HEATERS] += d.flow_lpm;
                            });
    }
}

void FlowRows::next_day() {
    const auto day_floats = std::size_t(MINUTES_PER_DAY) * BLOCK_HEATERS;
    const auto tail_floats = std::size_t(tail_rows_) * BLOCK_HEATERS;
    std::copy_n(rows_.begin() + std::ptrdiff_t(day_floats), tail_floats, rows_.begin());
    std::fill(rows_.begin() + std::ptrdiff_t(tail_floats), rows_.end(), 0.0f);
}

void FlowRows::clear() { std::fill(rows_.begin(), rows_.end(), 0.0f); }

}  // namespace ewhflex
