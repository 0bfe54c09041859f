// One Philox call per heater of a block, a vector of counters at a time: the amortised random
// number generation of the hot path. Instantiated per arch next to the minute step.
#pragma once

#include "heater_block.hpp"
#include "philox_lanes.hpp"

namespace ewhflex::kernels {
namespace {

alignas(64) inline constexpr std::uint32_t LANE_INDEX[16] = {0, 1, 2,  3,  4,  5,  6,  7,
                                                               8, 9, 10, 11, 12, 13, 14, 15};

inline std::uint32_t lane_indices(std::uint32_t first, std::uint32_t) { return first; }
template <class A>
inline xsimd::batch<std::uint32_t, A> lane_indices(std::uint32_t first,
                                                   xsimd::batch<std::uint32_t, A>) {
    using U = xsimd::batch<std::uint32_t, A>;
    return U(first) + U::load_aligned(LANE_INDEX);
}
inline void store_words(std::uint32_t* p, std::uint32_t v) { *p = v; }
template <class A>
inline void store_words(std::uint32_t* p, xsimd::batch<std::uint32_t, A> v) {
    v.store_aligned(p);
}

template <class U>
inline void philox_block(const PhiloxBlockCounter& c, PhiloxBlockWords& out) {
    constexpr int W = int(sizeof(U) / sizeof(std::uint32_t));
    static_assert(BLOCK_HEATERS % W == 0 && W <= 16);
    for (int i = 0; i < BLOCK_HEATERS; i += W) {
        U c0(c.c0), c2(c.c2), c3(c.c3);
        U c1 = lane_indices(c.first_index + std::uint32_t(i), U{});
        philox4x32_10(c0, c1, c2, c3, c.k0, c.k1);
        store_words(out.word[0] + i, c0);
        store_words(out.word[1] + i, c1);
        store_words(out.word[2] + i, c2);
        store_words(out.word[3] + i, c3);
    }
}

}  // namespace
}  // namespace ewhflex::kernels
