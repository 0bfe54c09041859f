// The overload set that lets one template body run on a float (the scalar reference) or on
// an xsimd batch. Everything here has internal linkage or is a template, so no function is
// shared between translation units compiled for different instruction sets: the linker
// would keep one copy, compiled for whichever set came first.
// Only exactly rounded operations appear: the scalar and vector results are bit-identical.
#pragma once

#include <cmath>
#include <cstdint>
#include <xsimd/xsimd.hpp>

namespace ewhflex::kernels {
namespace {

template <class F>
using Mask = decltype(std::declval<F>() > std::declval<F>());

template <class F>
inline constexpr int LANES = 1;
template <class A>
inline constexpr int LANES<xsimd::batch<float, A>> = int(xsimd::batch<float, A>::size);

// ---- scalar: float lanes, bool masks ------------------------------------------------------
inline float load_lanes(const float* p, float) {
    return *p;
}
inline void store_lanes(float* p, float v) {
    *p = v;
}
inline float divide(float a, float b) {
    return a / b;
}
inline float select(bool m, float a, float b) {
    return m ? a : b;
}
inline bool select_mask(bool m, bool a, bool b) {
    return m ? a : b;
}
inline bool mask_and(bool a, bool b) {
    return a && b;
}
inline bool mask_or(bool a, bool b) {
    return a || b;
}
inline bool mask_not(bool a) {
    return !a;
}
inline bool any_lane(bool m) {
    return m;
}
inline unsigned lane_bits(bool m) {
    return m ? 1u : 0u;
}
// x rounded toward zero (exact).
inline float whole(float x) {
    return std::trunc(x);
}
// A whole number in float lanes (exact: below 2^24) stored as integers.
inline void store_whole(std::uint32_t* p, float v) {
    *p = std::uint32_t(std::int32_t(v));
}

// ---- batches --------------------------------------------------------------------------------
template <class A>
inline xsimd::batch<float, A> load_lanes(const float* p, xsimd::batch<float, A>) {
    return xsimd::batch<float, A>::load_aligned(p);  // member form: xsimd 8.1's free one ignores A
}
template <class A>
inline void store_lanes(float* p, xsimd::batch<float, A> v) {
    v.store_aligned(p);
}
// The correctly rounded quotient. xsimd 8.1 divides NEON floats with a reciprocal estimate
// and two Newton steps (a few ulps off), so NEON64 uses the AArch64 division instruction.
template <class A>
inline xsimd::batch<float, A> divide_tag(xsimd::batch<float, A> a, xsimd::batch<float, A> b,
                                         xsimd::generic) {
    return a / b;
}
#if XSIMD_WITH_NEON64
template <class A>
inline xsimd::batch<float, A> divide_tag(xsimd::batch<float, A> a, xsimd::batch<float, A> b,
                                         xsimd::neon64) {
    return vdivq_f32(a, b);
}
#endif
template <class A>
inline xsimd::batch<float, A> divide(xsimd::batch<float, A> a, xsimd::batch<float, A> b) {
    return divide_tag(a, b, A{});
}
template <class A>
inline xsimd::batch<float, A> select(xsimd::batch_bool<float, A> m, xsimd::batch<float, A> a,
                                     xsimd::batch<float, A> b) {
    return xsimd::select(m, a, b);
}
template <class A>
inline xsimd::batch_bool<float, A> select_mask(xsimd::batch_bool<float, A> m,
                                               xsimd::batch_bool<float, A> a,
                                               xsimd::batch_bool<float, A> b) {
    return (m & a) | ((!m) & b);
}
template <class A>
inline xsimd::batch_bool<float, A> mask_and(xsimd::batch_bool<float, A> a,
                                            xsimd::batch_bool<float, A> b) {
    return a & b;
}
template <class A>
inline xsimd::batch_bool<float, A> mask_or(xsimd::batch_bool<float, A> a,
                                           xsimd::batch_bool<float, A> b) {
    return a | b;
}
template <class A>
inline xsimd::batch_bool<float, A> mask_not(xsimd::batch_bool<float, A> a) {
    return !a;
}
template <class A>
inline bool any_lane(xsimd::batch_bool<float, A> m) {
    return xsimd::any(m);
}
template <class A>
inline xsimd::batch<float, A> whole(xsimd::batch<float, A> x) {
    return xsimd::trunc(x);
}
template <class A>
inline void store_whole(std::uint32_t* p, xsimd::batch<float, A> v) {
    // The integers' bits are the same signed or unsigned: the values are below 2^24.
    xsimd::to_int(v).store_unaligned(reinterpret_cast<std::int32_t*>(p));
}

// One bit per lane, lane 0 in bit 0. xsimd 8.1 has no mask(), so read the register.
#if XSIMD_WITH_AVX512F
template <class A>
inline unsigned lane_bits_tag(xsimd::batch_bool<float, A> m, xsimd::avx512f) {
    return unsigned(__mmask16(m));
}
#endif
#if XSIMD_WITH_AVX
template <class A>
inline unsigned lane_bits_tag(xsimd::batch_bool<float, A> m, xsimd::avx) {
    return unsigned(_mm256_movemask_ps(m));
}
#endif
#if XSIMD_WITH_NEON64
template <class A>
inline unsigned lane_bits_tag(xsimd::batch_bool<float, A> m, xsimd::neon64) {
    const uint32x4_t lane_bit = {1u, 2u, 4u, 8u};  // a true lane is all ones
    return vaddvq_u32(vandq_u32(m, lane_bit));
}
#endif
template <class A>
inline unsigned lane_bits(xsimd::batch_bool<float, A> m) {
    return lane_bits_tag(m, A{});
}

// The bits of the lanes of the group from `first_heater` that hold one of a block's
// `active_heaters` (lane_bits' order).
template <class F>
inline unsigned active_lane_bits(int active_heaters, int first_heater) {
    constexpr int W = LANES<F>;
    const int active = active_heaters - first_heater;
    if (active >= W) return W == 32 ? ~0u : (1u << W) - 1u;
    return active <= 0 ? 0u : (1u << active) - 1u;
}

}  // namespace
}  // namespace ewhflex::kernels
