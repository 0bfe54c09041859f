#include "kernel_table.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "cpu_features.hpp"
#include "kernels.hpp"

namespace ewhflex::kernels {
namespace {

bool always() {
    return true;
}
#ifdef EWHFLEX_KERNELS_X86
// The lists are the kernels' compile flags (kernels/CMakeLists.txt).
bool has_avx2() {
    return x86_supports(EWHFLEX_AVX2_ISA);
}
bool has_avx512bw() {
    return x86_supports(EWHFLEX_AVX512BW_ISA);
}
#endif

// The kernels this build compiled for its processor family, best first.
constexpr Kernel TABLE[] = {
#ifdef EWHFLEX_KERNELS_X86
    {"avx512bw", 16, step_block_avx512bw, step_transition_avx512bw, philox_batch_avx512bw,
     has_avx512bw},
    {"avx2", 8, step_block_avx2, step_transition_avx2, philox_batch_avx2, has_avx2},
#endif
#ifdef EWHFLEX_KERNELS_NEON64
    {"neon64", 4, step_block_neon64, step_transition_neon64, philox_batch_neon64,
     aarch64_has_asimd},
#endif
    {"reference", 1, step_block_reference, step_transition_reference, philox_batch_reference,
     always},
};

}  // namespace

std::span<const Kernel> kernel_table() {
    return TABLE;
}

std::string available_kernel_names() {
    std::vector<std::string_view> names;
    for (const Kernel& k : TABLE)
        if (k.available()) names.push_back(k.name);
    return fmt::format("{}", fmt::join(names, ", "));
}

const Kernel& select_kernel(std::string_view requested, std::string_view option) {
    std::string origin(option);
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
            throw KernelChoiceError(origin, "kernel '" + std::string(requested) +
                                                "' is compiled in but this CPU or OS does not "
                                                "support it; available here: " +
                                                available_kernel_names());
        return k;
    }
    std::vector<std::string_view> known{"best"};
    for (const Kernel& k : TABLE) known.push_back(k.name);
    throw KernelChoiceError(origin,
                            "unknown kernel '" + std::string(requested) +
                                "'; expected one of: " + fmt::format("{}", fmt::join(known, ", ")));
}

}  // namespace ewhflex::kernels
