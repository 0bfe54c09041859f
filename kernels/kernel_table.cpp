#include "kernel_table.hpp"

#include <cpuid.h>

#include <array>
#include <cstdlib>
#include <stdexcept>

#include "kernels.hpp"

namespace ewhflex::kernels {
namespace {

struct CpuFeatures {
    bool avx2 = false;
    bool avx512bw = false;
};

// xsimd 8.1 reads CPUID only (TOOLCHAIN G10); the XGETBV check makes sure the operating
// system saves the YMM (and, for AVX-512, opmask and ZMM) state before we use them.
CpuFeatures detect_cpu() {
    CpuFeatures f;
    unsigned eax, ebx, ecx, edx;
    if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return f;
    const bool osxsave = ecx & bit_OSXSAVE;
    const bool fma = ecx & bit_FMA;
    if (!osxsave) return f;
    unsigned xcr0_lo, xcr0_hi;
    __asm__("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
    const bool ymm_state = (xcr0_lo & 0x6) == 0x6;
    const bool zmm_state = (xcr0_lo & 0xe6) == 0xe6;
    if (!__get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx)) return f;
    const bool bmi = (ebx & bit_BMI) && (ebx & bit_BMI2);
    f.avx2 = ymm_state && (ebx & bit_AVX2) && fma && bmi;
    f.avx512bw = f.avx2 && zmm_state && (ebx & bit_AVX512F) && (ebx & bit_AVX512CD) &&
                 (ebx & bit_AVX512DQ) && (ebx & bit_AVX512BW) && (ebx & bit_AVX512VL);
    return f;
}

const CpuFeatures& cpu() {
    static const CpuFeatures features = detect_cpu();
    return features;
}

bool always() {
    return true;
}
bool has_avx2() {
    return cpu().avx2;
}
bool has_avx512bw() {
    return cpu().avx512bw;
}

constexpr std::array<Kernel, 3> TABLE{{
    {"avx512bw", 16, step_block_avx512bw, step_transition_avx512bw, philox_batch_avx512bw,
     has_avx512bw},
    {"avx2", 8, step_block_avx2, step_transition_avx2, philox_batch_avx2, has_avx2},
    {"reference", 1, step_block_reference, step_transition_reference, philox_batch_reference,
     always},
}};

}  // namespace

std::span<const Kernel> kernel_table() {
    return TABLE;
}

std::string available_kernel_names() {
    std::string names;
    for (const Kernel& k : TABLE) {
        if (!k.available()) continue;
        if (!names.empty()) names += ", ";
        names += k.name;
    }
    return names;
}

const Kernel& select_kernel(std::string_view requested) {
    std::string origin = "--arch";
    if (requested.empty()) {
        const char* env = std::getenv("EWHFLEX_ARCH");
        if (env != nullptr && *env != '\0') {
            requested = env;
            origin = "EWHFLEX_ARCH";
        }
    }
    if (requested.empty() || requested == "best") {
        for (const Kernel& k : TABLE)
            if (k.available()) return k;
    }
    for (const Kernel& k : TABLE) {
        if (k.name != requested) continue;
        if (!k.available())
            throw std::invalid_argument(origin + ": kernel '" + std::string(requested) +
                                        "' is compiled in but this CPU or OS does not support "
                                        "it; available here: " +
                                        available_kernel_names());
        return k;
    }
    throw std::invalid_argument(origin + ": unknown kernel '" + std::string(requested) +
                                "'; expected one of: best, avx512bw, avx2, reference");
}

}  // namespace ewhflex::kernels
