#include "memory_estimate.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "input_error.hpp"
#include "simulation.hpp"

namespace ewhflex {
namespace {

// Fixed costs: the program, TBB, the inputs and the T_0^min pass (L profiles x 96 quarters,
// the top 1 % kept per quarter).
constexpr std::uint64_t BASELINE_BYTES = 64ull << 20;
// One worker's heater block, draws and households (measured: well under 4 MB).
constexpr std::uint64_t PER_THREAD_BYTES = 4ull << 20;

// In double: the product of a few counts read from files must not wrap around.
double conditions(const Scenario& s) {
    return double(s.months.size()) * OPERATING_CONDITIONS;
}

double types(const Inputs& in) {
    return double(in.zones.size()) * double(in.classes.size());
}

std::uint64_t saturated(double bytes) {
    return bytes >= 1.8e19 ? UINT64_MAX : std::uint64_t(bytes);
}

}  // namespace

std::uint64_t estimated_cached_bytes(const Scenario& s, const Inputs& in) {
    const double replicas = replicas_used(s);
    return saturated(types(in) * (replicas + 1) * conditions(s) * sizeof(ConditionTally));
}

std::uint64_t estimated_run_bytes(const Scenario& s, const Inputs& in, int threads) {
    const double replicas = replicas_used(s);
    const double tally = sizeof(ConditionTally);
    const double p = threads;
    // Tallies of every type (full sample and replicas), one more copy per type being
    // simulated (<= threads), each worker's own replica tallies; then the area profiles of
    // the full sample and the replicas, 1440 doubles per (area, month, condition).
    const double tallies = (replicas + 1) * conditions(s) * tally * (2 * types(in) + 2 * p);
    const double profiles = (replicas + 1) * double(s.areas.size()) * conditions(s) * 1440 * 8 * 2;
    return saturated(double(BASELINE_BYTES) + p * double(PER_THREAD_BYTES) + tallies + profiles);
}

std::optional<std::uint64_t> available_memory_bytes() {
    std::ifstream meminfo("/proc/meminfo");
    std::string line;
    while (std::getline(meminfo, line))
        if (line.starts_with("MemAvailable:")) {
            std::istringstream fields(line.substr(13));
            std::uint64_t kib = 0;
            if (fields >> kib) return kib * 1024;
        }
    return std::nullopt;
}

void check_memory(std::uint64_t needed, const std::string& where, const std::string& what) {
    const auto available = available_memory_bytes();
    if (available && needed > *available)
        throw InputError(where, 0, 0,
                         fmt::format("{} would need about {:.1f} GiB of memory, more than the "
                                     "{:.1f} GiB available (MemAvailable); expected fewer "
                                     "replicas, months, areas, zones or classes",
                                     what, double(needed) / double(1ull << 30),
                                     double(*available) / double(1ull << 30)));
}

}  // namespace ewhflex
