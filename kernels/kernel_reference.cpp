// The scalar reference: the templated step at width one, baseline x86-64 flags.
#include "kernels.hpp"
#include "minute_step.hpp"
#include "philox_block.hpp"

namespace ewhflex::kernels {

void step_block_reference(const StepParams& p, const HouseholdBlock& hh, ThermalBlock& st,
                          const float* flow_rows, MinuteSpan span) {
    step_block<float, 1>(p, hh, st, flow_rows, span);
}

void philox_block_reference(const PhiloxBlockCounter& c, PhiloxBlockWords& out) {
    philox_block<std::uint32_t>(c, out);
}

}  // namespace ewhflex::kernels
