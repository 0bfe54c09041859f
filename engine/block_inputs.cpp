#include "block_inputs.hpp"

#include <algorithm>

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

namespace {

PhiloxWords philox_words(const BlockId& id, std::uint32_t heater, std::uint32_t day,
                         std::uint32_t slot) {
    return philox(id.seed, Stream::HeaterDraws, id.type_id, heater, day, slot);
}

}  // namespace

void sample_households(const Scenario& s, const BlockId& id, kernels::PhiloxBlockFn philox,
                       kernels::HouseholdBlock& hh, kernels::ThermalBlock& initial) {
    hh = kernels::HouseholdBlock{};
    initial = kernels::ThermalBlock{};
    hh.active_heaters = id.active_heaters;
    const auto first = std::uint32_t(id.first_heater);
    kernels::PhiloxBlockWords room, state;
    philox({id.seed, std::uint32_t(Stream::Household), id.type_id, first, 0, HOUSEHOLD_SLOT_ROOM},
           room);
    philox({id.seed, std::uint32_t(Stream::Household), id.type_id, first, 0, HOUSEHOLD_SLOT_STATE},
           state);
    const float delta = float(s.half_band_c());
    for (int i = 0; i < BLOCK_HEATERS; ++i) {
        // Padding lanes of a partial block get harmless values; nothing counts them.
        initial.hot_fraction[i] = 1.0f;
        if (i >= id.active_heaters) continue;
        hh.room_min_c[i] = float(s.room_min_c.lo) +
                           float(s.room_min_c.hi - s.room_min_c.lo) * uniform01(room.word[0][i]);
        hh.room_max_c[i] = float(s.room_max_c.lo) +
                           float(s.room_max_c.hi - s.room_max_c.lo) * uniform01(room.word[1][i]);
        hh.cooled[i] = uniform01_double(room.word[2][i]) < s.cooled_share ? 1.0f : 0.0f;
        initial.theta_c[i] = -delta + (2.0f * delta) * uniform01(room.word[3][i]);
        initial.on[i] = float(state.word[0][i] >> 31);
    }
}

FlowRows::FlowRows(int max_duration_min)
    : tail_rows_(max_duration_min),
      rows_(std::size_t(MINUTES_PER_DAY + max_duration_min) * BLOCK_HEATERS, 0.0f) {}

void FlowRows::add_day(const DrawModel& model, const BlockId& id, std::uint32_t day,
                       kernels::PhiloxBlockFn philox) {
    // The Poisson words of four hours for the whole block come from one vectorised call; the
    // rare hours with draws then make one scalar call per draw. For each heater the draws are
    // added in the order of DrawModel::for_each_draw, so the sums are the same bits.
    const auto first = std::uint32_t(id.first_heater);
    kernels::PhiloxBlockWords counts;
    for (int group = 0; group < 6; ++group) {
        philox({id.seed, std::uint32_t(Stream::HeaterDraws), id.type_id, first, day,
                count_slot(4 * group)},
               counts);
        for (int i = 0; i < id.active_heaters; ++i) {
            float* column = rows_.data() + i;
            for (int k = 0; k < 4; ++k) {
                const int hour = 4 * group + k;
                const int n = model.poisson(counts.word[k][i], hour);
                for (int j = 0; j < n; ++j) {
                    const Draw d = model.draw(philox_words(id, first + std::uint32_t(i), day,
                                                           draw_slot(hour, j)),
                                              hour);
                    // Overlapping draws add (SPEC.md section 3).
                    for (int m = d.start_minute; m < d.start_minute + d.duration_min; ++m)
                        column[m * BLOCK_HEATERS] += d.flow_lpm;
                }
            }
        }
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
