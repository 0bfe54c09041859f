#include <cpuid.h>

#include <array>
#include <stdexcept>
#include <string>

#include "cpu_features.hpp"

namespace ewhflex::kernels {
namespace {

enum class Reg { ebx, ecx };
enum class State { sse, ymm, zmm };  // the XCR0 register state the extension needs

struct Extension {
    std::string_view name;  // as in GCC's -m<name>
    unsigned leaf;          // CPUID leaf (sub-leaf 0)
    Reg reg;
    unsigned bit;
    State state;
};

constexpr std::array<Extension, 13> EXTENSIONS{{
    {"sse3", 1, Reg::ecx, bit_SSE3, State::sse},
    {"ssse3", 1, Reg::ecx, bit_SSSE3, State::sse},
    {"sse4.1", 1, Reg::ecx, bit_SSE4_1, State::sse},
    {"sse4.2", 1, Reg::ecx, bit_SSE4_2, State::sse},
    {"popcnt", 1, Reg::ecx, bit_POPCNT, State::sse},
    {"xsave", 1, Reg::ecx, bit_XSAVE, State::sse},
    {"avx", 1, Reg::ecx, bit_AVX, State::ymm},
    {"avx2", 7, Reg::ebx, bit_AVX2, State::ymm},
    {"avx512f", 7, Reg::ebx, bit_AVX512F, State::zmm},
    {"avx512cd", 7, Reg::ebx, bit_AVX512CD, State::zmm},
    {"avx512dq", 7, Reg::ebx, bit_AVX512DQ, State::zmm},
    {"avx512bw", 7, Reg::ebx, bit_AVX512BW, State::zmm},
    {"avx512vl", 7, Reg::ebx, bit_AVX512VL, State::zmm},
}};

struct Cpu {
    unsigned leaf1_ecx = 0, leaf7_ebx = 0;
    bool ymm_saved = false, zmm_saved = false;
};

// CPUID says what the processor has; XGETBV says whether the OS saves the YMM (and, for
// AVX-512, the opmask and ZMM) registers across context switches, without which they are
// unusable. xsimd 8.1's own detection reads CPUID only, so the kernels do not use it.
Cpu read_cpu() {
    Cpu c;
    unsigned eax, ebx, ecx, edx;
    if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return c;
    c.leaf1_ecx = ecx;
    if (ecx & bit_OSXSAVE) {
        unsigned xcr0_lo, xcr0_hi;
        __asm__("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
        c.ymm_saved = (xcr0_lo & 0x6) == 0x6;
        c.zmm_saved = (xcr0_lo & 0xe6) == 0xe6;
    }
    if (__get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx)) c.leaf7_ebx = ebx;
    return c;
}

bool supported(const Extension& e, const Cpu& c) {
    const unsigned word = e.leaf == 1 ? c.leaf1_ecx : c.leaf7_ebx;
    const bool state = e.state == State::sse || (e.state == State::ymm ? c.ymm_saved : c.zmm_saved);
    return (word & e.bit) != 0 && state;
}

}  // namespace

bool x86_supports(std::string_view isa_list) {
    static const Cpu cpu = read_cpu();
    bool all = true;
    while (!isa_list.empty()) {
        const std::size_t comma = isa_list.find(',');
        const std::string_view name = isa_list.substr(0, comma);
        isa_list = comma == std::string_view::npos ? "" : isa_list.substr(comma + 1);
        const Extension* found = nullptr;
        for (const Extension& e : EXTENSIONS)
            if (e.name == name) found = &e;
        if (found == nullptr)
            throw std::logic_error("x86 extension '" + std::string(name) +
                                   "' has no CPU check (kernels/cpu_x86.cpp)");
        all = all && supported(*found, cpu);
    }
    return all;
}

}  // namespace ewhflex::kernels
