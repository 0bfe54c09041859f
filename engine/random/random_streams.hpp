// Where every random number of a run comes from (docs/model.md §5). Philox4x32-10 is a pure
// function of (counter, key): key = (seed, stream), counter = (sub-aggregate type, heater or
// profile index, day, slot). A number therefore depends only on its identity, never on the
// thread, block, lane or instruction set that asks for it.
#pragma once

#include <Random123/philox.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace ewhflex {

// Append-only: changing a value changes every result of that stream.
enum class Stream : std::uint32_t {
    Household = 1,    // room thresholds, cooling, initial temperature and thermostat
    HeaterDraws = 2,  // hot-water draws of the simulated heaters
    T0minDraws = 3,   // the L draw profiles of the T_0^min percentile (Sec. II.E)
    Activation = 4,   // each heater's switch and release delay in staggered events
};

using PhiloxWords = std::array<std::uint32_t, 4>;

inline PhiloxWords philox(std::uint32_t seed, Stream stream, std::uint32_t type_id,
                          std::uint32_t index, std::uint32_t day, std::uint32_t slot) {
    const r123::Philox4x32::ctr_type ctr{{type_id, index, day, slot}};
    const r123::Philox4x32::key_type key{{seed, std::uint32_t(stream)}};
    const auto out = r123::Philox4x32{}(ctr, key);
    return {out[0], out[1], out[2], out[3]};
}

// Slots of the draw streams: the Poisson counts of four hours share one call; draw j of hour
// h has a call of its own (start minute, duration, flow).
inline constexpr int MAX_DRAWS_PER_HOUR = 64;
inline constexpr std::uint32_t count_slot(int hour) {
    return std::uint32_t(hour / 4);
}
inline constexpr std::uint32_t draw_slot(int hour, int draw) {
    return 64u + std::uint32_t(hour * MAX_DRAWS_PER_HOUR + draw);
}
// Slots of the household stream.
inline constexpr std::uint32_t HOUSEHOLD_SLOT_ROOM = 0;   // T_e,min, T_e,max, cooled, T_0
inline constexpr std::uint32_t HOUSEHOLD_SLOT_STATE = 1;  // initial thermostat

// Uniform in (0, 1), exactly representable: ((x >> 8) | 1) * 2^-24 (docs/model.md §5).
inline float uniform01(std::uint32_t x) {
    return float((x >> 8) | 1u) * 0x1p-24f;
}
// Uniform in (0, 1) at double resolution, for comparisons with probabilities.
inline double uniform01_double(std::uint32_t x) {
    return (double(x) + 0.5) * 0x1p-32;
}
// Uniform integer in [0, n) by multiply-shift: exact and without the float rounding of n*u.
inline int uniform_below(std::uint32_t x, int n) {
    return int((std::uint64_t(x) * std::uint64_t(n)) >> 32);
}

// Stable identity of a sub-aggregate type (zone, class): FNV-1a of "zone/class". It does not
// depend on which areas or months a run selects, so zone B / 80 l is the same households in
// every run and every area that contains zone B.
inline std::uint32_t subaggregate_type_id(std::string_view zone, std::string_view ewh_class) {
    std::uint32_t h = 2166136261u;
    auto mix = [&h](std::string_view s) {
        for (unsigned char c : s) h = (h ^ c) * 16777619u;
    };
    mix(zone);
    mix("/");
    mix(ewh_class);
    return h;
}

}  // namespace ewhflex
