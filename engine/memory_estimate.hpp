// An up-front estimate of the memory a run needs, so that a run that cannot fit is refused
// with the estimate instead of ending in bad_alloc (docs/robustness.md gives the formula).
#pragma once

#include <cstdint>
#include <optional>

#include "inputs.hpp"
#include "scenario.hpp"

namespace ewhflex {

// Bytes a run of `s` on `threads` threads holds at its peak, estimated from above.
std::uint64_t estimated_run_bytes(const Scenario& s, const Inputs& in, int threads);
// Bytes the simulation cache of a sweep keeps for one case's simulations.
std::uint64_t estimated_cached_bytes(const Scenario& s, const Inputs& in);

// MemAvailable of /proc/meminfo, or nothing where it cannot be read.
std::optional<std::uint64_t> available_memory_bytes();

// Throws InputError(where, ...) with the estimate when `needed` exceeds MemAvailable.
void check_memory(std::uint64_t needed, const std::string& where, const std::string& what);

}  // namespace ewhflex
