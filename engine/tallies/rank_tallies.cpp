#include "rank_tallies.hpp"

#include <cstdint>

#include "cluster.hpp"

namespace ewhflex {
namespace {

void visit_counts(EventTally& t, auto&& visit) {
    for (std::int64_t& on : t.base_on) visit(on);
    for (std::int64_t& on : t.event_on) visit(on);
    for (std::int64_t* v : {&t.base_episodes, &t.base_cold, &t.event_episodes, &t.event_cold})
        visit(*v);
}

// Every count in one fixed order packed into one message, summed, and unpacked.
void sum_counts_to_root(auto&& for_each_count) {
    std::vector<std::int64_t> counts;
    for_each_count([&](std::int64_t& v) { counts.push_back(v); });
    cluster::sum_to_root(counts);
    std::size_t next = 0;
    for_each_count([&](std::int64_t& v) { v = counts[next++]; });
}

}  // namespace

void sum_to_root(std::vector<ConditionTallies>& replica_tallies) {
    sum_counts_to_root([&](auto&& visit) {
        for (ConditionTallies& tallies : replica_tallies) tallies.for_each_count(visit);
    });
}

void sum_to_root(ReplicaTallies<EventTally>& event_replica) {
    sum_counts_to_root([&](auto&& visit) {
        event_replica.for_each([&](EventTally& t) { visit_counts(t, visit); });
    });
}

}  // namespace ewhflex
