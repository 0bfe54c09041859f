// AVX-512 kernel: this TU alone is compiled with the AVX-512 flags (kernels/CMakeLists.txt). Four
// 16-lane groups (the whole 64-heater block) stay in registers across the minutes.
#include "controller_codes.hpp"
#include "cpu_features.hpp"
#include "kernel_table.hpp"
#include "minute_step.hpp"
#include "philox_batch.hpp"

namespace ewhflex::kernels {
namespace {

void step_block_avx512bw(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                         const BlockCondition* conditions, int count) {
    step_block<xsimd::batch<float, xsimd::avx512bw>, 4>(hh, flow_rows, range, conditions, count);
}

void step_transition_avx512bw(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                              const TransitionCondition& condition) {
    step_transition<xsimd::batch<float, xsimd::avx512bw>>(hh, flow_rows, range, condition);
}

void philox_batch_avx512bw(const PhiloxBatch& b) {
    philox_batch<xsimd::batch<std::uint32_t, xsimd::avx512bw>>(b);
}

ControllerCounts controller_codes_avx512bw(const ThermalBlock& st, int active,
                                           const ControllerBins& bins, std::uint32_t* codes) {
    return controller_codes<xsimd::batch<float, xsimd::avx512bw>>(st, active, bins, codes);
}

}  // namespace

// This kernel's row of kernel_table() (kernels/CMakeLists.txt places it among the rows): data
// only, so that nothing of the check runs with this file's instruction-set flags.
extern constinit const Kernel avx512bw_kernel{.name = "avx512bw",
                                              .lanes = 16,
                                              .step_block = step_block_avx512bw,
                                              .step_transition = step_transition_avx512bw,
                                              .philox_batch = philox_batch_avx512bw,
                                              .controller_codes = controller_codes_avx512bw,
                                              .check = x86_supports,
                                              .isa = EWHFLEX_AVX512BW_ISA};

}  // namespace ewhflex::kernels
