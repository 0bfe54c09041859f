// Philox4x32-10 (Salmon et al., SC'11; Random123's philox4x32) written once as a template on
// the lane type U: std::uint32_t for one counter, xsimd::batch<std::uint32_t, A> for one
// counter per lane. Bit-identical to r123::Philox4x32 (tested against its known answers).
#pragma once

#include <cstdint>
#include <xsimd/xsimd.hpp>

namespace ewhflex::kernels {
namespace {

inline constexpr std::uint32_t PHILOX_M0 = 0xD2511F53u;
inline constexpr std::uint32_t PHILOX_M1 = 0xCD9E8D57u;
inline constexpr std::uint32_t PHILOX_W0 = 0x9E3779B9u;  // Weyl key increments
inline constexpr std::uint32_t PHILOX_W1 = 0xBB67AE85u;

// 32 x 32 -> 64-bit product split into high and low words. xsimd 8.1 has no mulhi.
inline void mulhilo(std::uint32_t m, std::uint32_t x, std::uint32_t& hi, std::uint32_t& lo) {
    const std::uint64_t p = std::uint64_t(m) * x;
    hi = std::uint32_t(p >> 32);
    lo = std::uint32_t(p);
}

#if XSIMD_WITH_AVX512F
template <class A>
inline void mulhilo_tag(std::uint32_t m, xsimd::batch<std::uint32_t, A> x,
                        xsimd::batch<std::uint32_t, A>& hi, xsimd::batch<std::uint32_t, A>& lo,
                        xsimd::avx512f) {
    const __m512i mv = _mm512_set1_epi32(int(m));
    const __m512i xv = x;
    const __m512i even = _mm512_mul_epu32(mv, xv);                        // lanes 0, 2, ...
    const __m512i odd = _mm512_mul_epu32(mv, _mm512_srli_epi64(xv, 32));  // lanes 1, 3, ...
    lo = _mm512_mask_blend_epi32(0xAAAA, even, _mm512_slli_epi64(odd, 32));
    hi = _mm512_mask_blend_epi32(0xAAAA, _mm512_srli_epi64(even, 32), odd);
}
#endif
#if XSIMD_WITH_AVX2
template <class A>
inline void mulhilo_tag(std::uint32_t m, xsimd::batch<std::uint32_t, A> x,
                        xsimd::batch<std::uint32_t, A>& hi, xsimd::batch<std::uint32_t, A>& lo,
                        xsimd::avx2) {
    const __m256i mv = _mm256_set1_epi32(int(m));
    const __m256i xv = x;
    const __m256i even = _mm256_mul_epu32(mv, xv);
    const __m256i odd = _mm256_mul_epu32(mv, _mm256_srli_epi64(xv, 32));
    lo = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
    hi = _mm256_blend_epi32(_mm256_srli_epi64(even, 32), odd, 0xAA);
}
#endif
#if XSIMD_WITH_NEON64
template <class A>
inline void mulhilo_tag(std::uint32_t m, xsimd::batch<std::uint32_t, A> x,
                        xsimd::batch<std::uint32_t, A>& hi, xsimd::batch<std::uint32_t, A>& lo,
                        xsimd::neon64) {
    const uint32x4_t xv = x;
    const uint64x2_t low = vmull_u32(vget_low_u32(xv), vdup_n_u32(m));  // lanes 0, 1
    const uint64x2_t high = vmull_high_u32(xv, vdupq_n_u32(m));         // lanes 2, 3
    // Little-endian: each 64-bit product is (low word, high word) in 32-bit lanes.
    lo = vuzp1q_u32(vreinterpretq_u32_u64(low), vreinterpretq_u32_u64(high));
    hi = vuzp2q_u32(vreinterpretq_u32_u64(low), vreinterpretq_u32_u64(high));
}
#endif
template <class A>
inline void mulhilo(std::uint32_t m, xsimd::batch<std::uint32_t, A> x,
                    xsimd::batch<std::uint32_t, A>& hi, xsimd::batch<std::uint32_t, A>& lo) {
    mulhilo_tag(m, x, hi, lo, A{});
}

// Ten rounds on a counter (c0..c3) with key (k0, k1); the result replaces the counter.
template <class U>
inline void philox4x32_10(U& c0, U& c1, U& c2, U& c3, std::uint32_t k0, std::uint32_t k1) {
    for (int round = 0; round < 10; ++round) {
        if (round > 0) {
            k0 += PHILOX_W0;
            k1 += PHILOX_W1;
        }
        U hi0, lo0, hi1, lo1;
        mulhilo(PHILOX_M0, c0, hi0, lo0);
        mulhilo(PHILOX_M1, c2, hi1, lo1);
        const U n0 = hi1 ^ c1 ^ U(k0);
        const U n2 = hi0 ^ c3 ^ U(k1);
        c0 = n0;
        c1 = lo1;
        c2 = n2;
        c3 = lo0;
    }
}

}  // namespace
}  // namespace ewhflex::kernels
