// NEON kernel (AArch64 Advanced SIMD, part of the baseline: no extra flags). Four 4-lane
// groups (16 heaters) stay in registers across the minutes; AArch64 has 32 vector registers.
#include "controller_codes.hpp"
#include "cpu_features.hpp"
#include "kernel_table.hpp"
#include "minute_step.hpp"
#include "philox_batch.hpp"

namespace ewhflex::kernels {
namespace {

void step_block_neon64(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                       const BlockCondition* conditions, int count) {
    step_block<xsimd::batch<float, xsimd::neon64>, 4>(hh, flow_rows, range, conditions, count);
}

void step_transition_neon64(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                            const TransitionCondition& condition) {
    step_transition<xsimd::batch<float, xsimd::neon64>>(hh, flow_rows, range, condition);
}

void philox_batch_neon64(const PhiloxBatch& b) {
    philox_batch<xsimd::batch<std::uint32_t, xsimd::neon64>>(b);
}

ControllerCounts controller_codes_neon64(const ThermalBlock& st, int active,
                                         const ControllerBins& bins, std::uint32_t* codes) {
    return controller_codes<xsimd::batch<float, xsimd::neon64>>(st, active, bins, codes);
}

}  // namespace

// This kernel's row of kernel_table() (kernels/CMakeLists.txt places it among the rows): data
// only, so that nothing of the check runs with this file's instruction-set flags.
extern constinit const Kernel neon64_kernel{.name = "neon64",
                                            .lanes = 4,
                                            .step_block = step_block_neon64,
                                            .step_transition = step_transition_neon64,
                                            .philox_batch = philox_batch_neon64,
                                            .controller_codes = controller_codes_neon64,
                                            .check = aarch64_supports,
                                            .isa = EWHFLEX_NEON64_ISA};

}  // namespace ewhflex::kernels
