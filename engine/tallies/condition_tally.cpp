#include "condition_tally.hpp"

namespace ewhflex {

using kernels::MINUTES_PER_DAY;

void ConditionTally::add(const ConditionTally& o) {
    for (int m = 0; m < MINUTES_PER_DAY; ++m) on[m] += o.on[m];
    episodes += o.episodes;
    cold_episodes += o.cold_episodes;
}

void EventTally::add(const EventTally& o) {
    for (std::size_t t = 0; t < base_on.size(); ++t) {
        base_on[t] += o.base_on[t];
        event_on[t] += o.event_on[t];
    }
    base_episodes += o.base_episodes;
    base_cold += o.base_cold;
    event_episodes += o.event_episodes;
    event_cold += o.event_cold;
}

}  // namespace ewhflex
