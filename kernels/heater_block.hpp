// Structure-of-arrays state of one block of heaters and the parameters of one minute step.
// This header is the interface between the engine (baseline flags) and the kernels (one
// translation unit per instruction set); it holds plain data only.
#pragma once

#include <cstdint>

namespace ewhflex::kernels {

// Heaters per SoA block: four AVX-512 registers, eight AVX2 registers. Every array below is
// 64-byte aligned so that each lane group loads with aligned vector loads.
inline constexpr int BLOCK_HEATERS = 64;
inline constexpr int MINUTES_PER_DAY = 1440;
inline constexpr int HOURS_PER_DAY = 24;

// What a household brings that does not depend on the set-point: its room-temperature
// thresholds (Sec. II.C) and whether it has air cooling.
struct alignas(64) HouseholdBlock {
    float room_min_c[BLOCK_HEATERS];
    float room_max_c[BLOCK_HEATERS];
    float cooled[BLOCK_HEATERS];         // 1 = air-cooled house, 0 = not
    int active_heaters = BLOCK_HEATERS;  // the last block of a simulation may be partial
};

// Thermal state of a block under one operating condition. The tank temperature is stored as
// the deviation from the set-point, theta = T - T_sp: near the thermostat thresholds a float
// then resolves 2.4e-7 K instead of 7.6e-6 K at 65 degC, so the standing loss of one minute
// (about 0.01 K) is rounded 30 times more finely and thermostat switching times move less.
struct alignas(64) ThermalBlock {
    float theta_c[BLOCK_HEATERS];
    float on[BLOCK_HEATERS];             // thermostat state q, 0 or 1
    float hot_fraction[BLOCK_HEATERS];   // f of eq. (6), held for the whole episode
    float was_drawing[BLOCK_HEATERS];    // 1 if the previous minute had a draw
    float episodes[BLOCK_HEATERS];       // withdrawal episodes started in measured minutes
    float cold_episodes[BLOCK_HEATERS];  // of which started at or below T*
};

// Constants of one (class, month, operating condition), already divided through so that the
// step is a handful of multiplies and adds. All temperatures are relative to T_sp.
struct StepParams {
    float loss_per_min;              // t_s / (R S_w V rho)              eq. (1), shell loss
    float draw_per_lpm;              // t_s / (60 V)                      eq. (1), withdrawal
    float heat_c_per_min;            // t_s P^n / (S_w V rho)             eq. (1), heating
    float half_band_c;               // Delta, eq. (2)
    float cold_offset_c;             // T_sp - T_o
    float desired_offset_c;          // T* - T_sp
    float desired_minus_cold_c;      // T* - T_o
    float setpoint_c;                // T_sp
    float ambient_c[HOURS_PER_DAY];  // mean outside temperature per hour of this zone-month
};

// Minutes [begin, end) of one day.
struct MinuteRange {
    int begin = 0;
    int end = MINUTES_PER_DAY;
};

// What the virtual battery (docs/model.md §22) counts of a measured condition in each minute,
// from the states at the minute's start: the heaters with theta < theta_max (that may still
// be switched on) and the heaters on with theta <= theta_lo (that may not be switched off).
struct SwitchCounts {
    float theta_max;
    float theta_lo;
    std::int32_t* chargeable;  // [minute of the call's day], added to
    std::int32_t* sheddable;
};

// One operating condition of a block in a kernel call: its constants, its state and, in
// measured minutes, where the number of heaters on during each minute is added (and, for the
// battery, its switching counts). A null on_count is warm-up: nothing is counted, episodes
// neither.
struct BlockCondition {
    const StepParams* params;
    ThermalBlock* state;
    std::int32_t* on_count;
    const SwitchCounts* switch_counts = nullptr;  // measured minutes only; null: none
};

// A condition whose set-point changes during a call, heater by heater (an activation event's
// switch-on or release, docs/model.md §19): heater i holds `from` before minute
// switch_minute[i] of the call's day and `to` from it on. switch_minute may lie outside the
// call's range (already switched, or not yet). The state's theta is relative to each heater's
// current set-point. on_count is never null: events are always measured.
struct TransitionCondition {
    const StepParams* from;
    const StepParams* to;
    const float* switch_minute;  // BLOCK_HEATERS whole minutes, 64-byte aligned
    ThermalBlock* state;
    std::int32_t* on_count;
};

// What the dispatch's priority controller (docs/model.md §20) reads off a block's states at
// a minute's start. Each heater's temperature bin of theta = T - T_sp: 1 degC bins over
// [-64, -16), `fine` bins over [-16, 16), 1 degC bins over [16, 32), each part clamped, so
// the bin is a monotone function of theta. Its code is its entry in the caller's histogram:
// may_on_entry + bin if the controller may switch it on (off, theta < theta_max),
// may_off_entry + bin if it may switch it off (on, theta > theta_lo), none_entry otherwise
// and for the lanes past the block's active heaters. Entries are below 2^24.
inline constexpr int CONTROLLER_BINS_BELOW = 48, CONTROLLER_BINS_ABOVE = 16;
struct ControllerBins {
    float theta_max;  // T_max - T_sp of the block's type
    float theta_lo;   // T_0^min - T_sp: the comfort limit of switching off
    int fine;         // bins over [-16, 16) degC, at most 1024
    std::uint32_t may_on_entry, may_off_entry, none_entry;
};
// The block's heaters on, on below theta_max, and that the controller may switch on and off.
struct ControllerCounts {
    std::int32_t on = 0, on_below_max = 0, may_on = 0, may_off = 0;
};
// Writes the codes of the block's BLOCK_HEATERS lanes and returns its counts.
using ControllerCodesFn = ControllerCounts (*)(const ThermalBlock&, int active_heaters,
                                               const ControllerBins&, std::uint32_t* codes);

// A batch of Philox4x32-10 counters {c0, c1[i], c2, c3[i]} with one key {k0, k1}: the random
// words of many heaters (or draws) at once. out[w * stride + i] receives word w of counter i.
// The arrays hold `count` rounded up to a multiple of PHILOX_BATCH_ALIGN entries.
inline constexpr int PHILOX_BATCH_ALIGN = 16;
struct PhiloxBatch {
    std::uint32_t k0, k1, c0, c2;
    const std::uint32_t* c1;
    const std::uint32_t* c3;
    int count;
    std::uint32_t* out;
    int stride;
};
using PhiloxBatchFn = void (*)(const PhiloxBatch&);

// Steps `count` conditions of one block through the minutes of `range`. The conditions share
// the block's households and flows (docs/model.md §5), so a kernel may step several of them
// in the same pass over the flow rows; each condition's results are those of stepping it
// alone. flow_rows: minute-major mixed flows, flow_rows[m * BLOCK_HEATERS + heater].
using StepBlockFn = void (*)(const HouseholdBlock&, const float* flow_rows, MinuteRange,
                             const BlockCondition* conditions, int count);
// Steps one condition of a block whose set-point changes inside `range`.
using StepTransitionFn = void (*)(const HouseholdBlock&, const float* flow_rows, MinuteRange,
                                  const TransitionCondition&);

}  // namespace ewhflex::kernels
