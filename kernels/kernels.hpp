// Entry points of the scalar reference kernel (kernel_reference.cpp), which the tests call
// directly as the model the vector kernels are compared with. The vector kernels have no
// entry points of their own: each kernel_<isa>.cpp defines its row of the table
// (kernel_table.hpp), which is how the engine reaches it.
#pragma once

#include "heater_block.hpp"

namespace ewhflex::kernels {

void step_block_reference(const HouseholdBlock&, const float* flow_rows, MinuteRange,
                          const BlockCondition* conditions, int count);
void step_transition_reference(const HouseholdBlock&, const float* flow_rows, MinuteRange,
                               const TransitionCondition&);
void philox_batch_reference(const PhiloxBatch&);
ControllerCounts controller_codes_reference(const ThermalBlock&, int active_heaters,
                                            const ControllerBins&, std::uint32_t* codes);

}  // namespace ewhflex::kernels
