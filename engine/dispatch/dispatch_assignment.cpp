#include "dispatch_assignment.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "run_table.hpp"

namespace ewhflex {
namespace {

// A dispatch steps its fleet a few candidate windows (the search's passes, each of one to three
// bids, plus the probe of the first minute) and one final pass over window and horizon, for
// the whole fleet and again for each replica's sub-fleet (the same factor for every dispatch of
// a run, so left out).
std::int64_t dispatch_cost(const DispatchSpec& d) {
    return 6 * std::int64_t(d.window_min) + d.horizon_min;
}

}  // namespace

std::vector<DispatchUnit> dispatch_units(const RunTable& run,
                                         const std::vector<DispatchSpec>& specs) {
    std::map<int, std::vector<std::size_t>> by_start;  // start -> spec indices, in spec order
    for (std::size_t i = 0; i < specs.size(); ++i) by_start[specs[i].start_min].push_back(i);
    std::vector<DispatchUnit> units;
    for (std::size_t mi = 0; mi < run.months.size(); ++mi)
        for (int day = 0; day < run.measured_days; ++day)
            for (const auto& [start, indices] : by_start) {
                std::int64_t cost = 0;
                for (std::size_t i : indices) cost += dispatch_cost(specs[i]);
                for (std::size_t a = 0; a < run.areas.size(); ++a)
                    units.push_back({mi, day, start, a, indices, cost});
            }
    return units;
}

std::vector<int> unit_owners(std::span<const std::int64_t> costs, int ranks) {
    // At least 1, so that units of no cost all go to rank 0.
    const std::int64_t total =
        std::max<std::int64_t>(1, std::accumulate(costs.begin(), costs.end(), std::int64_t(0)));
    std::vector<int> owners(costs.size(), 0);
    std::int64_t before = 0;
    for (std::size_t u = 0; u < costs.size(); ++u) {
        // The midpoint before + cost/2 falls in share floor(ranks * midpoint / total), in
        // integers (twice the midpoint) so that every rank computes the same owner.
        const std::int64_t twice_mid = 2 * before + costs[u];
        owners[u] = int(std::min<std::int64_t>(ranks - 1, twice_mid * ranks / (2 * total)));
        before += costs[u];
    }
    return owners;
}

}  // namespace ewhflex
