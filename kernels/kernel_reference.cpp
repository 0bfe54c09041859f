// The scalar reference: the templated step at width one, baseline x86-64 flags.
#include "kernels.hpp"
#include "minute_step.hpp"
#include "philox_batch.hpp"

namespace ewhflex::kernels {

void step_block_reference(const StepParams& p, const HouseholdBlock& hh, ThermalBlock& st,
                          const float* flow_rows, MinuteSpan span) {
    step_block<float, 1>(p, hh, st, flow_rows, span);
}

void philox_batch_reference(const PhiloxBatch& b) {
    philox_batch<std::uint32_t>(b);
}

}  // namespace ewhflex::kernels
