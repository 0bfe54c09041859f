// The scalar reference: the templated step at width one, the target's baseline flags.
#include "controller_codes.hpp"
#include "kernel_table.hpp"
#include "kernels.hpp"
#include "minute_step.hpp"
#include "philox_batch.hpp"

namespace ewhflex::kernels {

void step_block_reference(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                          const BlockCondition* conditions, int count) {
    step_block<float, 1>(hh, flow_rows, range, conditions, count);
}

void step_transition_reference(const HouseholdBlock& hh, const float* flow_rows, MinuteRange range,
                               const TransitionCondition& condition) {
    step_transition<float>(hh, flow_rows, range, condition);
}

void philox_batch_reference(const PhiloxBatch& b) {
    philox_batch<std::uint32_t>(b);
}

ControllerCounts controller_codes_reference(const ThermalBlock& st, int active,
                                            const ControllerBins& bins, std::uint32_t* codes) {
    return controller_codes<float>(st, active, bins, codes);
}

namespace {

// The reference needs nothing beyond the baseline of the target.
bool baseline(std::string_view isa_list) {
    return isa_list.empty();
}

}  // namespace

// The last row of kernel_table(), always available.
extern constinit const Kernel reference_kernel{.name = "reference",
                                               .lanes = 1,
                                               .step_block = step_block_reference,
                                               .step_transition = step_transition_reference,
                                               .philox_batch = philox_batch_reference,
                                               .controller_codes = controller_codes_reference,
                                               .check = baseline,
                                               .isa = ""};

}  // namespace ewhflex::kernels
