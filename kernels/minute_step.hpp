// The physics of one heater for one minute (SPEC.md section 2), written once as a template on
// the lane type F: float for the scalar reference, xsimd::batch<float, A> for the SIMD kernels.
// Branches are masks; the only branch is "does any lane start an episode", which changes
// speed, never results.
#pragma once

#include <bit>

#include "heater_block.hpp"
#include "lane_ops.hpp"

namespace ewhflex::kernels {
namespace {

// Room temperature of Sec. II.C for one hour, returned as T_sp - T_e.
template <class F>
inline F room_offset_c(const StepParams& p, const HouseholdBlock& hh, int first_heater,
                       float ambient_c) {
    const F ambient(ambient_c);
    const F room_min = load_lanes(hh.room_min_c + first_heater, F{});
    const F room_max = load_lanes(hh.room_max_c + first_heater, F{});
    const Mask<F> cooled = load_lanes(hh.cooled + first_heater, F{}) > F(0.5f);
    const F room = select(ambient < room_min, room_min,
                          select(mask_and(ambient > room_max, cooled), room_max, ambient));
    return F(p.setpoint_c) - room;
}

// The state of one lane group that stays in registers across the minutes of a call.
template <class F>
struct LaneGroup {
    F theta_c;
    F hot_fraction;
    Mask<F> was_drawing;  // the previous minute had a draw
    F room_offset_c;
    Mask<F> on;
};

// Steps 1-5 of SPEC.md section 2. Returns nothing: the power of the minute is the `on` mask
// as it was before this call (step 6), which the caller counts.
template <class F, bool Measure>
inline void minute_step(const StepParams& p, LaneGroup<F>& g, F flow_lpm, ThermalBlock& st,
                        int first_heater) {
    const F zero(0.0f);
    const Mask<F> drawing = flow_lpm > zero;
    const Mask<F> start = mask_and(drawing, mask_not(g.was_drawing));
    if (any_lane(start)) {
        // eq. (6): the mix is set by the tank temperature at the episode's first minute; a
        // tank at or below T* delivers undiluted water and the episode counts as cold.
        const Mask<F> hot_enough = g.theta_c > F(p.desired_offset_c);
        const F mix = F(p.desired_minus_cold_c) / (g.theta_c + F(p.cold_offset_c));
        g.hot_fraction = select(start, select(hot_enough, mix, F(1.0f)), g.hot_fraction);
        if constexpr (Measure) {
            float* episodes = st.episodes + first_heater;
            float* cold = st.cold_episodes + first_heater;
            const F one(1.0f);
            store_lanes(episodes, load_lanes(episodes, F{}) + select(start, one, zero));
            store_lanes(cold, load_lanes(cold, F{}) +
                                  select(mask_and(start, mask_not(hot_enough)), one, zero));
        }
    }
    g.was_drawing = drawing;
    // eq. (1), explicit Euler over t_s = 60 s. heat - (loss + drain) is, bit for bit, SPEC.md's
    // (-loss - drain) + heat (negation is exact), with one dependent operation fewer.
    const F hot_flow_lpm = g.hot_fraction * flow_lpm;
    const F loss = (g.theta_c + g.room_offset_c) * F(p.loss_per_min);
    const F drain = (hot_flow_lpm * F(p.draw_per_lpm)) * (g.theta_c + F(p.cold_offset_c));
    const F heat = select(g.on, F(p.heat_c_per_min), zero);
    g.theta_c = g.theta_c + (heat - (loss + drain));
    // eq. (2), hysteresis on the new temperature.
    const F band(p.half_band_c);
    g.on = mask_or(g.theta_c < zero - band, mask_and(g.on, mask_not(g.theta_c > band)));
}

// Steps GROUPS lane groups of a block through a span of minutes, keeping their state in
// registers from the first minute to the last.
template <class F, int GROUPS, bool Measure>
inline void step_lane_groups(const StepParams& p, const HouseholdBlock& hh, ThermalBlock& st,
                             const float* flow_rows, MinuteSpan span, int first_heater) {
    constexpr int W = LANES<F>;
    LaneGroup<F> g[GROUPS];
    unsigned active_bits[GROUPS];
    for (int k = 0; k < GROUPS; ++k) {
        const int h = first_heater + k * W;
        g[k].theta_c = load_lanes(st.theta_c + h, F{});
        g[k].hot_fraction = load_lanes(st.hot_fraction + h, F{});
        g[k].was_drawing = load_lanes(st.was_drawing + h, F{}) > F(0.0f);
        g[k].on = load_lanes(st.on + h, F{}) > F(0.5f);
        const int active = hh.active_heaters - h;
        active_bits[k] = active >= W ? (W == 32 ? ~0u : (1u << W) - 1u)
                                     : (active <= 0 ? 0u : (1u << active) - 1u);
    }
    for (int m = span.begin; m < span.end;) {
        const int hour = m / 60;
        const int hour_end = std::min(span.end, (hour + 1) * 60);
        for (int k = 0; k < GROUPS; ++k)
            g[k].room_offset_c = room_offset_c<F>(p, hh, first_heater + k * W, p.ambient_c[hour]);
        for (; m < hour_end; ++m) {
            const float* row = flow_rows + m * BLOCK_HEATERS + first_heater;
            int on_now = 0;
#pragma GCC unroll 8
            for (int k = 0; k < GROUPS; ++k) {
                if constexpr (Measure) on_now += std::popcount(lane_bits(g[k].on) & active_bits[k]);
                minute_step<F, Measure>(p, g[k], load_lanes(row + k * W, F{}), st,
                                        first_heater + k * W);
            }
            if constexpr (Measure) span.on_count[m] += on_now;
        }
    }
    for (int k = 0; k < GROUPS; ++k) {
        const int h = first_heater + k * W;
        store_lanes(st.theta_c + h, g[k].theta_c);
        store_lanes(st.hot_fraction + h, g[k].hot_fraction);
        store_lanes(st.was_drawing + h, select(g[k].was_drawing, F(1.0f), F(0.0f)));
        store_lanes(st.on + h, select(g[k].on, F(1.0f), F(0.0f)));
    }
}

// The whole block, GROUPS lane groups at a time. This is the function every kernel TU
// instantiates; the scalar reference is F = float, GROUPS = 1.
template <class F, int GROUPS>
inline void step_block(const StepParams& p, const HouseholdBlock& hh, ThermalBlock& st,
                       const float* flow_rows, MinuteSpan span) {
    constexpr int STRIDE = LANES<F> * GROUPS;
    static_assert(BLOCK_HEATERS % STRIDE == 0, "a block must hold whole lane groups");
    for (int h = 0; h < BLOCK_HEATERS; h += STRIDE) {
        if (h >= hh.active_heaters) break;  // padding lanes of a partial block stay untouched
        if (span.on_count)
            step_lane_groups<F, GROUPS, true>(p, hh, st, flow_rows, span, h);
        else
            step_lane_groups<F, GROUPS, false>(p, hh, st, flow_rows, span, h);
    }
}

}  // namespace
}  // namespace ewhflex::kernels
