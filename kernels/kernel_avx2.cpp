// AVX2 kernel: this TU alone is compiled with the AVX2 flags (kernels/CMakeLists.txt). Four 8-lane
// groups (32 heaters) stay in registers across the minutes.
#include "controller_codes.hpp"
#include "cpu_features.hpp"
#include "kernel_table.hpp"
#include "minute_step.hpp"
#include "philox_batch.hpp"

namespace ewhflex::kernels {
namespace {

void step_block_avx2(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                     const BlockCondition* conditions, int count) {
    step_block<xsimd::batch<float, xsimd::avx2>, 4>(hh, flow_rows, range, conditions, count);
}

void step_transition_avx2(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                          const TransitionCondition& condition) {
    step_transition<xsimd::batch<float, xsimd::avx2>>(hh, flow_rows, range, condition);
}

void philox_batch_avx2(const PhiloxBatch& b) {
    philox_batch<xsimd::batch<std::uint32_t, xsimd::avx2>>(b);
}

ControllerCounts controller_codes_avx2(const ThermalBlock& st, int active,
                                       const ControllerBins& bins, std::uint32_t* codes) {
    return controller_codes<xsimd::batch<float, xsimd::avx2>>(st, active, bins, codes);
}

}  // namespace

// This kernel's row of kernel_table() (kernels/CMakeLists.txt places it among the rows): data
// only, so that nothing of the check runs with this file's instruction-set flags.
extern constinit const Kernel avx2_kernel{.name = "avx2",
                                          .lanes = 8,
                                          .step_block = step_block_avx2,
                                          .step_transition = step_transition_avx2,
                                          .philox_batch = philox_batch_avx2,
                                          .controller_codes = controller_codes_avx2,
                                          .check = x86_supports,
                                          .isa = EWHFLEX_AVX2_ISA};

}  // namespace ewhflex::kernels
