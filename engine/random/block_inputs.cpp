#include "block_inputs.hpp"

#include <algorithm>
#include <utility>

#include "room_table.hpp"
#include "scenario.hpp"
#include "thermal_table.hpp"

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

void sample_households(const Scenario& s, const BlockId& id, kernels::PhiloxBatchFn philox,
                       kernels::HouseholdBlock& hh, kernels::ThermalBlock& initial) {
    hh = kernels::HouseholdBlock{};
    initial = kernels::ThermalBlock{};
    hh.active_heaters = id.active_heaters;
    CounterBatch batch;  // counter i: the room slot of heater i; i + 64: its state slot
    for (std::uint32_t slot : {HOUSEHOLD_SLOT_ROOM, HOUSEHOLD_SLOT_STATE})
        for (int i = 0; i < BLOCK_HEATERS; ++i)
            batch.push(std::uint32_t(id.first_heater + i), slot);
    batch.run(philox, id.seed, Stream::Household, id.type_id, 0);
    const float delta = float(s.thermal().half_band_c());
    for (int i = 0; i < BLOCK_HEATERS; ++i) {
        // Padding lanes of a partial block get harmless values; nothing counts them.
        initial.hot_fraction[i] = 1.0f;
        if (i >= id.active_heaters) continue;
        hh.room_min_c[i] =
            float(s.room().room_min_c.lo) +
            float(s.room().room_min_c.hi - s.room().room_min_c.lo) * uniform01(batch.word(i, 0));
        hh.room_max_c[i] =
            float(s.room().room_max_c.lo) +
            float(s.room().room_max_c.hi - s.room().room_max_c.lo) * uniform01(batch.word(i, 1));
        hh.cooled[i] = uniform01_double(batch.word(i, 2)) < s.room().cooled_share ? 1.0f : 0.0f;
        initial.theta_c[i] = -delta + (2.0f * delta) * uniform01(batch.word(i, 3));
        initial.on[i] = float(batch.word(BLOCK_HEATERS + i, 0) >> 31);
    }
}

FlowRows::FlowRows(int max_duration_min)
    : rows_(std::size_t(MINUTES_PER_DAY + max_duration_min) * BLOCK_HEATERS, 0.0f) {}

void FlowRows::add_day(const DrawModel& model, const BlockId& id, std::uint32_t day,
                       kernels::PhiloxBatchFn philox) {
    // Two vectorised batches: the Poisson words of every (heater, four hours), then one
    // counter per draw. Each heater's draws are added in the order of
    // DrawModel::for_each_draw (hour, then draw index), so the flow sums are the same bits.
    counts_.clear();
    for (int i = 0; i < id.active_heaters; ++i)
        for (int group = 0; group < 6; ++group)
            counts_.push(std::uint32_t(id.first_heater + i), count_slot(4 * group));
    counts_.run(philox, id.seed, Stream::HeaterDraws, id.type_id, day);

    draws_.clear();
    draw_hour_.clear();
    std::vector<int> draws_of_heater(std::size_t(id.active_heaters) + 1, 0);
    for (int i = 0; i < id.active_heaters; ++i) {
        for (int hour = 0; hour < 24; ++hour) {
            const int n = model.poisson(counts_.word(6 * i + hour / 4, hour % 4), hour);
            for (int j = 0; j < n; ++j) {
                draws_.push(std::uint32_t(id.first_heater + i), draw_slot(hour, j));
                draw_hour_.push_back(std::int8_t(hour));
            }
        }
        draws_of_heater[std::size_t(i) + 1] = draws_.size();
    }
    draws_.run(philox, id.seed, Stream::HeaterDraws, id.type_id, day);

    for (int i = 0; i < id.active_heaters; ++i) {
        float* column = rows_.data() + i;
        for (int r = draws_of_heater[std::size_t(i)]; r < draws_of_heater[std::size_t(i) + 1];
             ++r) {
            const Draw d = model.draw(draws_.words(r), draw_hour_[std::size_t(r)]);
            // Overlapping draws add (docs/model.md §4).
            for (int m = d.start_minute; m < d.start_minute + d.duration_min; ++m)
                column[m * BLOCK_HEATERS] += d.flow_lpm;
            written_.push_back({i, d.start_minute, d.start_minute + d.duration_min});
        }
    }
}

void FlowRows::next_day() {
    auto cell = [this](int column, int minute) -> float& {
        return rows_[std::size_t(minute) * BLOCK_HEATERS + std::size_t(column)];
    };
    // Clear today, then carry what ran past midnight (overlapping spans copy the same values
    // again, harmlessly), then clear the carried-from cells.
    for (const Span& w : written_)
        for (int m = w.begin; m < std::min(w.end, MINUTES_PER_DAY); ++m) cell(w.column, m) = 0.0f;
    std::vector<Span> carried;
    for (const Span& w : written_) {
        if (w.end <= MINUTES_PER_DAY) continue;
        const int from = std::max(w.begin, MINUTES_PER_DAY);
        for (int m = from; m < w.end; ++m) cell(w.column, m - MINUTES_PER_DAY) = cell(w.column, m);
        carried.push_back({w.column, from - MINUTES_PER_DAY, w.end - MINUTES_PER_DAY});
    }
    for (const Span& c : carried)
        for (int m = c.begin; m < c.end; ++m) cell(c.column, m + MINUTES_PER_DAY) = 0.0f;
    written_ = std::move(carried);
}

void FlowRows::clear() {
    for (const Span& w : written_)
        for (int m = w.begin; m < w.end; ++m)
            rows_[std::size_t(m) * BLOCK_HEATERS + std::size_t(w.column)] = 0.0f;
    written_.clear();
}

}  // namespace ewhflex
