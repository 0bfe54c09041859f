// Philox for a batch of counters, a vector of them at a time: the amortised random-number
// generation of the hot path. Instantiated per arch next to the minute step.
#pragma once

#include "heater_block.hpp"
#include "philox_lanes.hpp"

namespace ewhflex::kernels {
namespace {

inline std::uint32_t load_words(const std::uint32_t* p, std::uint32_t) {
    return *p;
}
inline void store_words(std::uint32_t* p, std::uint32_t v) {
    *p = v;
}
template <class A>
inline xsimd::batch<std::uint32_t, A> load_words(const std::uint32_t* p,
                                                 xsimd::batch<std::uint32_t, A>) {
    return xsimd::batch<std::uint32_t, A>::load_unaligned(p);
}
template <class A>
inline void store_words(std::uint32_t* p, xsimd::batch<std::uint32_t, A> v) {
    v.store_unaligned(p);
}

template <class U>
inline void philox_batch(const PhiloxBatch& b) {
    constexpr int W = int(sizeof(U) / sizeof(std::uint32_t));
    static_assert(PHILOX_BATCH_ALIGN % W == 0);
    for (int i = 0; i < b.count; i += W) {
        U c0(b.c0), c2(b.c2);
        U c1 = load_words(b.c1 + i, U{});
        U c3 = load_words(b.c3 + i, U{});
        philox4x32_10(c0, c1, c2, c3, b.k0, b.k1);
        store_words(b.out + i, c0);
        store_words(b.out + b.stride + i, c1);
        store_words(b.out + 2 * b.stride + i, c2);
        store_words(b.out + 3 * b.stride + i, c3);
    }
}

}  // namespace
}  // namespace ewhflex::kernels
