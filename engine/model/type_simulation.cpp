#include "type_simulation.hpp"

#include "condition_list.hpp"
#include "run_table.hpp"
#include "scenario.hpp"

namespace ewhflex {

TypeTallies simulate_type(const Scenario& s, const Inputs& in, const SubaggregateType& type,
                          const SetPointTable& set_points, const std::vector<EventSpec>& events,
                          const DrawModel& draws, const kernels::Kernel& kernel, BlockRange blocks,
                          const std::atomic<bool>* cancel) {
    const TypeConditions tc = condition_list(s, in, type, set_points, events);
    SimulationResult result = simulate(s, draws, tc.setup, kernel, blocks, cancel);
    const std::size_t months = s.run().months.size();
    TypeTallies out{
        ConditionTallies(1, months),
        std::vector<ConditionTallies>(result.replica.replicas(), ConditionTallies(1, months)),
        std::move(result.event_replica)};
    for (std::size_t mi = 0; mi < months; ++mi) {
        for (int k = 0; k < OPERATING_CONDITIONS; ++k) {
            const std::size_t condition = tc.stepped(mi, k);
            out.total(0, mi, k) = result.total[condition];
            for (std::size_t rep = 0; rep < result.replica.replicas(); ++rep)
                out.replicas[rep](0, mi, k) = result.replica(rep, condition);
        }
        // The battery counts one base per month, in month order (condition_list.cpp).
        out.total.battery(0, mi) = result.battery_replica.total(mi);
        for (std::size_t rep = 0; rep < result.battery_replica.replicas(); ++rep)
            out.replicas[rep].battery(0, mi) = result.battery_replica(rep, mi);
    }
    return out;
}

}  // namespace ewhflex
