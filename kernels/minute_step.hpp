// The physics of one heater for one minute (docs/model.md §2), written once as a template on
// the lane type F: float for the scalar reference, xsimd::batch<float, A> for the SIMD kernels.
// Branches are masks; the only branch is "does any lane start an episode", which changes
// speed, never results.
#pragma once

#include <algorithm>
#include <bit>
#include <cassert>

#include "heater_block.hpp"
#include "lane_ops.hpp"

namespace ewhflex::kernels {
namespace {

// The constants of one condition in lanes, copied out of StepParams before the minute loop:
// the loop's stores (episode counts, power counts) then cannot alias them, and the compiler
// keeps them in registers instead of reloading them every minute.
template <class F>
struct StepConstants {
    F loss_per_min, draw_per_lpm, heat_c_per_min, half_band_c, minus_half_band_c, cold_offset_c,
        desired_offset_c, desired_minus_cold_c, setpoint_c;
};
template <class F>
inline StepConstants<F> step_constants(const StepParams& p) {
    return {F(p.loss_per_min),     F(p.draw_per_lpm),          F(p.heat_c_per_min),
            F(p.half_band_c),      F(0.0f) - F(p.half_band_c), F(p.cold_offset_c),
            F(p.desired_offset_c), F(p.desired_minus_cold_c),  F(p.setpoint_c)};
}

// The state of one lane group (one condition, LANES<F> heaters) that stays in registers
// across the minutes of a call.
template <class F>
struct LaneGroup {
    F theta_c;
    F hot_draw;     // f * draw_per_lpm: the episode's withdrawal coefficient per l/min mixed
    F room_gain_c;  // -(T_sp - T_e) t_s/(R S_w V rho): the hour's room-loss term of eq. (1)
    Mask<F> on;
};

// Room temperature of Sec. II.C for one hour, and from it the hour's room-loss term.
template <class F>
inline void enter_hour(const StepConstants<F>& p, const HouseholdBlock& hh, int first_heater,
                       float ambient_c, LaneGroup<F>& g) {
    const F ambient(ambient_c);
    const F room_min = load_lanes(hh.room_min_c + first_heater, F{});
    const F room_max = load_lanes(hh.room_max_c + first_heater, F{});
    const Mask<F> cooled = load_lanes(hh.cooled + first_heater, F{}) > F(0.5f);
    const F room = select(ambient < room_min, room_min,
                          select(mask_and(ambient > room_max, cooled), room_max, ambient));
    g.room_gain_c = F(0.0f) - (p.setpoint_c - room) * p.loss_per_min;
}

// The episode's withdrawal coefficient from its hot fraction; the same operation wherever an
// episode's coefficient is formed, so that call boundaries do not change bits.
template <class F>
inline F hot_draw_of(const StepConstants<F>& p, F hot_fraction) {
    return hot_fraction * p.draw_per_lpm;
}

// Steps 1-2 of docs/model.md §2 for the lanes where an episode starts.
template <class F, bool Measure>
inline void start_episodes(const StepConstants<F>& p, LaneGroup<F>& g, Mask<F> start,
                           ThermalBlock& st, int first_heater) {
    // eq. (6): the mix is set by the tank temperature at the episode's first minute; a tank at
    // or below T* delivers undiluted water and the episode counts as cold.
    const Mask<F> hot_enough = g.theta_c > p.desired_offset_c;
    const F mix = divide(p.desired_minus_cold_c, g.theta_c + p.cold_offset_c);
    float* hot_fraction = st.hot_fraction + first_heater;
    const F f = select(start, select(hot_enough, mix, F(1.0f)), load_lanes(hot_fraction, F{}));
    store_lanes(hot_fraction, f);
    g.hot_draw = select(start, hot_draw_of(p, f), g.hot_draw);
    if constexpr (Measure) {
        float* episodes = st.episodes + first_heater;
        float* cold = st.cold_episodes + first_heater;
        const F one(1.0f), zero(0.0f);
        store_lanes(episodes, load_lanes(episodes, F{}) + select(start, one, zero));
        store_lanes(
            cold, load_lanes(cold, F{}) + select(mask_and(start, mask_not(hot_enough)), one, zero));
    }
}

// eq. (2): off above the band, on below it, unchanged inside. Applied to the new temperature
// after every step, and at a set-point change to the temperature relative to the new band.
template <class F>
inline Mask<F> thermostat(const StepConstants<F>& p, F theta_c, Mask<F> on) {
    return mask_or(theta_c < p.minus_half_band_c, mask_and(on, theta_c <= p.half_band_c));
}

// Steps 3-5 of docs/model.md §2. The power of the minute is the `on` mask as it was before
// this call (step 6), which the caller counts.
template <class F>
inline void heat_and_switch(const StepConstants<F>& p, LaneGroup<F>& g, F flow_lpm) {
    // eq. (1), explicit Euler over t_s = 60 s, regrouped as
    //   (theta - (T_sp - T_e) loss + q heat) - (theta loss + f w~ draw (T - T_o)),
    // where (T_sp - T_e) loss is fixed for the hour: three multiplies and four adds a minute,
    // and the chains from theta and from q to the new theta are three operations long. The
    // price is two more roundings at the scale of theta per minute; test_rounding.cpp holds
    // the result to a double-precision integration (docs/model.md section 15).
    const F drain = (g.hot_draw * flow_lpm) * (g.theta_c + p.cold_offset_c);
    const F loss = g.theta_c * p.loss_per_min;
    const F after_room_loss = g.theta_c + g.room_gain_c;
    const F gained = select(g.on, after_room_loss + p.heat_c_per_min, after_room_loss);
    g.theta_c = gained - (loss + drain);
    g.on = thermostat<F>(p, g.theta_c, g.on);
}

// Steps CONDS conditions x HEATER_GROUPS lane groups of heaters through a range of minutes,
// keeping their state in registers from the first minute to the last. Each minute's flows
// and episode starts are read once and serve all CONDS conditions: the starts depend on the
// flows only, so one branch decides for every condition. With Switching, every condition also
// counts the heaters within its switching limits (the battery of docs/model.md §22).
template <class F, int CONDS, int HEATER_GROUPS, bool Measure, bool Switching>
inline void step_lane_groups(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                             const BlockCondition* cond, int first_heater) {
    constexpr int W = LANES<F>;
    LaneGroup<F> g[CONDS][HEATER_GROUPS];
    Mask<F> was_drawing[HEATER_GROUPS];      // the previous minute had a draw
    unsigned drawing_before[HEATER_GROUPS];  // its lanes at the call's start, as stored
    unsigned active_bits[HEATER_GROUPS];
    StepConstants<F> constants[CONDS];
    std::int32_t* on_count[CONDS];
    F theta_max[CONDS], theta_lo[CONDS];
    for (int c = 0; c < CONDS; ++c) {
        constants[c] = step_constants<F>(*cond[c].params);
        on_count[c] = cond[c].on_count;
        if constexpr (Switching) {
            theta_max[c] = F(cond[c].switch_counts->theta_max);
            theta_lo[c] = F(cond[c].switch_counts->theta_lo);
        }
    }
    for (int j = 0; j < HEATER_GROUPS; ++j) {
        const int h = first_heater + j * W;
        // Every condition saw the same flows, so the first one's previous-minute flag is all's.
        assert(std::all_of(cond, cond + CONDS, [&](const BlockCondition& c) {
            return std::equal(c.state->was_drawing + h, c.state->was_drawing + h + W,
                              cond[0].state->was_drawing + h);
        }));
        was_drawing[j] = load_lanes(cond[0].state->was_drawing + h, F{}) > F(0.0f);
        drawing_before[j] = lane_bits(was_drawing[j]);
        active_bits[j] = active_lane_bits<F>(hh.active_heaters, h);
        for (int c = 0; c < CONDS; ++c) {
            const ThermalBlock& st = *cond[c].state;
            g[c][j].theta_c = load_lanes(st.theta_c + h, F{});
            g[c][j].hot_draw = hot_draw_of(constants[c], load_lanes(st.hot_fraction + h, F{}));
            g[c][j].on = load_lanes(st.on + h, F{}) > F(0.5f);
        }
    }
    for (int m = range.begin; m < range.end;) {
        const int hour = m / 60;
        const int hour_end = std::min(range.end, (hour + 1) * 60);
        for (int c = 0; c < CONDS; ++c)
            for (int j = 0; j < HEATER_GROUPS; ++j)
                enter_hour<F>(constants[c], hh, first_heater + j * W,
                              cond[c].params->ambient_c[hour], g[c][j]);
        for (; m < hour_end; ++m) {
            const float* row = flow_rows + m * BLOCK_HEATERS + first_heater;
            F flow[HEATER_GROUPS];
#pragma GCC unroll 4
            for (int j = 0; j < HEATER_GROUPS; ++j) {
                flow[j] = load_lanes(row + j * W, F{});
                const Mask<F> drawing = flow[j] > F(0.0f);
                const Mask<F> start = mask_and(drawing, mask_not(was_drawing[j]));
                if (any_lane(start))
#pragma GCC unroll 4
                    for (int c = 0; c < CONDS; ++c)
                        start_episodes<F, Measure>(constants[c], g[c][j], start, *cond[c].state,
                                                   first_heater + j * W);
                was_drawing[j] = drawing;
            }
#pragma GCC unroll 4
            for (int c = 0; c < CONDS; ++c) {
                int on_now = 0, chargeable = 0, sheddable = 0;
#pragma GCC unroll 4
                for (int j = 0; j < HEATER_GROUPS; ++j) {
                    if constexpr (Measure)
                        on_now += std::popcount(lane_bits(g[c][j].on) & active_bits[j]);
                    if constexpr (Switching) {
                        const Mask<F> below_max = g[c][j].theta_c < theta_max[c];
                        const Mask<F> comfort =
                            mask_and(g[c][j].on, g[c][j].theta_c <= theta_lo[c]);
                        chargeable += std::popcount(lane_bits(below_max) & active_bits[j]);
                        sheddable += std::popcount(lane_bits(comfort) & active_bits[j]);
                    }
                    heat_and_switch<F>(constants[c], g[c][j], flow[j]);
                }
                if constexpr (Measure) on_count[c][m] += on_now;
                if constexpr (Switching) {
                    cond[c].switch_counts->chargeable[m] += chargeable;
                    cond[c].switch_counts->sheddable[m] += sheddable;
                }
            }
        }
    }
    // The draw flags are stored only where they changed (they are every condition's): a caller
    // stepping one minute at a time, as the dispatch's controller does, then writes back the
    // lines of the temperatures and switches alone for most blocks.
    for (int j = 0; j < HEATER_GROUPS; ++j) {
        const int h = first_heater + j * W;
        const bool drawing_changed = lane_bits(was_drawing[j]) != drawing_before[j];
        for (int c = 0; c < CONDS; ++c) {
            ThermalBlock& st = *cond[c].state;
            store_lanes(st.theta_c + h, g[c][j].theta_c);
            if (drawing_changed)
                store_lanes(st.was_drawing + h, select(was_drawing[j], F(1.0f), F(0.0f)));
            store_lanes(st.on + h, select(g[c][j].on, F(1.0f), F(0.0f)));
        }
    }
}

// CONDS conditions over the whole block, CONDS x HEATER_GROUPS lane groups at a time.
template <class F, int CONDS, int HEATER_GROUPS, bool Measure, bool Switching>
inline void step_conditions(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                            const BlockCondition* cond) {
    constexpr int STRIDE = LANES<F> * HEATER_GROUPS;
    static_assert(BLOCK_HEATERS % STRIDE == 0, "a block must hold whole lane groups");
    for (int h = 0; h < BLOCK_HEATERS; h += STRIDE) {
        if (h >= hh.active_heaters) break;  // padding lanes of a partial block stay untouched
        step_lane_groups<F, CONDS, HEATER_GROUPS, Measure, Switching>(hh, flow_rows, range, cond,
                                                                      h);
    }
}

// What a kernel call counts of a condition: nothing (warm-up), the heaters on, or also the
// battery's switching counts.
enum class Counting { nothing, on, on_and_switching };
inline Counting counting(const BlockCondition& c) {
    if (c.on_count == nullptr) return Counting::nothing;
    return c.switch_counts == nullptr ? Counting::on : Counting::on_and_switching;
}

// How many of the conditions from `first` on can share a pass: a power of two up to
// `most`, all counting the same.
inline int conditions_per_pass(const BlockCondition* cond, int first, int count, int most) {
    int n = 1;
    while (n < most && first + 2 * n <= count) {
        bool same = true;
        for (int c = first + n; c < first + 2 * n; ++c)
            same = same && counting(cond[c]) == counting(cond[first]);
        if (!same) break;
        n *= 2;
    }
    return n;
}

// One pass of n (a power of two, at most GROUPS) conditions.
template <class F, int GROUPS, bool Measure, bool Switching>
inline void step_pass(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                      const BlockCondition* cond, int n) {
    if constexpr (GROUPS >= 4)
        if (n == 4)
            return step_conditions<F, 4, GROUPS / 4, Measure, Switching>(hh, flow_rows, range,
                                                                         cond);
    if constexpr (GROUPS >= 2)
        if (n == 2)
            return step_conditions<F, 2, GROUPS / 2, Measure, Switching>(hh, flow_rows, range,
                                                                         cond);
    step_conditions<F, 1, GROUPS, Measure, Switching>(hh, flow_rows, range, cond);
}

// Every condition of a block, GROUPS lane groups in registers at a time: up to GROUPS
// conditions per pass over the flows, GROUPS / conditions lane groups of heaters each. This
// is the function every kernel TU instantiates; the scalar reference is F = float,
// GROUPS = 1, one condition and one heater at a time. Conditions that count alike share
// passes, so a caller that wants many in one pass lists them together.
template <class F, int GROUPS>
inline void step_block(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                       const BlockCondition* cond, int count) {
    static_assert(GROUPS == 1 || GROUPS == 2 || GROUPS == 4, "passes of 1, 2 or 4 conditions");
    for (int first = 0; first < count;) {
        const int n = conditions_per_pass(cond, first, count, GROUPS);
        const BlockCondition* c = cond + first;
        switch (counting(*c)) {
            case Counting::nothing:
                step_pass<F, GROUPS, false, false>(hh, flow_rows, range, c, n);
                break;
            case Counting::on:
                step_pass<F, GROUPS, true, false>(hh, flow_rows, range, c, n);
                break;
            case Counting::on_and_switching:
                step_pass<F, GROUPS, true, true>(hh, flow_rows, range, c, n);
                break;
        }
        first += n;
    }
}

// Per lane, the constants of `to` where the heater has switched and of `from` elsewhere. The
// values are those a uniform call would splat, so a lane's bits do not depend on whether its
// minute ran here or in step_block.
template <class F>
inline StepConstants<F> select_constants(Mask<F> switched, const StepConstants<F>& to,
                                         const StepConstants<F>& from) {
    auto pick = [switched](F a, F b) { return select(switched, a, b); };
    return {pick(to.loss_per_min, from.loss_per_min),
            pick(to.draw_per_lpm, from.draw_per_lpm),
            pick(to.heat_c_per_min, from.heat_c_per_min),
            pick(to.half_band_c, from.half_band_c),
            pick(to.minus_half_band_c, from.minus_half_band_c),
            pick(to.cold_offset_c, from.cold_offset_c),
            pick(to.desired_offset_c, from.desired_offset_c),
            pick(to.desired_minus_cold_c, from.desired_minus_cold_c),
            pick(to.setpoint_c, from.setpoint_c)};
}

// One condition through minutes in which heaters change set-point, each at its own minute:
// the path of an event's switch-on and release only (step_block keeps the common path free of
// per-lane set-points). At a heater's switch minute the tank temperature is unchanged, so
// theta = T - T_sp moves by T_sp,from - T_sp,to, and the thermostat decides again on the new
// band before the minute's power is counted. The room-loss term depends on the set-point, so
// it is formed every minute, by the same operations enter_hour uses once an hour.
template <class F>
inline void step_transition(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                            const TransitionCondition& t) {
    constexpr int W = LANES<F>;
    const StepConstants<F> from = step_constants<F>(*t.from);
    const StepConstants<F> to = step_constants<F>(*t.to);
    const F shift(t.from->setpoint_c - t.to->setpoint_c);
    ThermalBlock& st = *t.state;
    for (int h = 0; h < BLOCK_HEATERS && h < hh.active_heaters; h += W) {
        const F switch_minute = load_lanes(t.switch_minute + h, F{});
        const unsigned active_bits = active_lane_bits<F>(hh.active_heaters, h);
        LaneGroup<F> g;
        g.theta_c = load_lanes(st.theta_c + h, F{});
        g.hot_draw = hot_draw_of(from, load_lanes(st.hot_fraction + h, F{}));
        g.on = load_lanes(st.on + h, F{}) > F(0.5f);
        Mask<F> was_drawing = load_lanes(st.was_drawing + h, F{}) > F(0.0f);
        for (int m = range.begin; m < range.end; ++m) {
            const F minute = F(float(m));
            const Mask<F> switching = minute == switch_minute;
            const StepConstants<F> p = select_constants(minute >= switch_minute, to, from);
            g.theta_c = select(switching, g.theta_c + shift, g.theta_c);
            g.on = select_mask(switching, thermostat<F>(p, g.theta_c, g.on), g.on);
            enter_hour<F>(p, hh, h, t.to->ambient_c[m / 60], g);
            const F flow = load_lanes(flow_rows + m * BLOCK_HEATERS + h, F{});
            const Mask<F> drawing = flow > F(0.0f);
            const Mask<F> start = mask_and(drawing, mask_not(was_drawing));
            if (any_lane(start)) start_episodes<F, true>(p, g, start, st, h);
            was_drawing = drawing;
            t.on_count[m] += std::popcount(lane_bits(g.on) & active_bits);
            heat_and_switch<F>(p, g, flow);
        }
        store_lanes(st.theta_c + h, g.theta_c);
        store_lanes(st.was_drawing + h, select(was_drawing, F(1.0f), F(0.0f)));
        store_lanes(st.on + h, select(g.on, F(1.0f), F(0.0f)));
    }
}

}  // namespace
}  // namespace ewhflex::kernels
