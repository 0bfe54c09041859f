// A run's integer tallies of every rank summed into rank 0's (docs/scale-out.md): each rank
// holds the tallies of its own heater blocks and zeros elsewhere, so the element-wise sum is
// the tally of all the blocks, exactly, whatever the rank count. The other ranks' tallies are
// left as they were. Every rank must call with tallies of the same shape.
#pragma once

#include <vector>

#include "activation.hpp"
#include "condition_tallies.hpp"
#include "replica_tallies.hpp"

namespace ewhflex {

// The replicas' (type, month, kind) tallies.
void sum_to_root(std::vector<ConditionTallies>& replica_tallies);
// One type's [replica][event] event tallies.
void sum_to_root(ReplicaTallies<EventTally>& event_replica);

}  // namespace ewhflex
