// The [run] table: the sample and what it covers (docs/parameters.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ewhflex {

struct RunTable {
    std::uint32_t seed = 20200101;
    long heaters = 100000;         // N, Sec. II.A
    long t0min_profiles = 500000;  // L, Sec. II.E
    int warmup_days = 2;
    int measured_days = 1;
    int replicas = 10;  // independent sub-samples of the N heaters, for confidence intervals
    std::vector<int> months{2, 5, 8, 11};
    std::vector<std::string> areas{"Sicily", "Italy"};
};

}  // namespace ewhflex
