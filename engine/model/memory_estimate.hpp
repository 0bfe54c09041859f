// An up-front estimate of the memory a run needs, so that a run that cannot fit is refused
// with the estimate instead of ending in bad_alloc (docs/robustness.md gives the formula).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "inputs.hpp"

namespace ewhflex {

struct Scenario;

// One part of an estimate: what it holds (with its counts) and what makes it smaller.
struct MemoryPart {
    std::string what;    // e.g. "the event tallies of 24 events x 12 months x 41 replica sets"
    std::string reduce;  // e.g. "fewer events (activation.start_min, ...), replicas or months"
    double bytes;
};

struct MemoryEstimate {
    std::vector<MemoryPart> parts;
    std::uint64_t total() const;
    const MemoryPart& largest() const;
};

// A run of `s` on `threads` threads at its peak, estimated from above, by part.
MemoryEstimate run_memory_estimate(const Scenario& s, const Inputs& in, int threads);
// Its total in bytes.
std::uint64_t estimated_run_bytes(const Scenario& s, const Inputs& in, int threads);
// Bytes the simulation cache of a sweep keeps for one case's simulations.
std::uint64_t estimated_cached_bytes(const Scenario& s, const Inputs& in);

// How many types' events run at once on `threads` threads (run_simulations.cpp): as many as
// there are threads, fewer when their event tallies would take more than a quarter of the
// usable memory; at least one.
int event_types_in_flight(const Scenario& s, const Inputs& in, int threads);

// MemAvailable of /proc/meminfo, or nothing where it cannot be read.
std::optional<std::uint64_t> available_memory_bytes();

// What this process may still allocate and what bounds it: the tightest of MemAvailable,
// the room left under RLIMIT_AS (ulimit -v) and RLIMIT_DATA, and under the memory limit of
// its cgroup and every ancestor (v2 memory.max - memory.current, v1 memory.limit_in_bytes -
// memory.usage_in_bytes); nothing when none can be read.
struct MemoryLimit {
    std::uint64_t bytes;
    std::string name;  // "MemAvailable", "RLIMIT_AS (ulimit -v)", "cgroup memory.max of /x"
};
std::optional<MemoryLimit> memory_limit();

// The room under the cgroup memory limits of the process whose /proc/PID/cgroup is
// `proc_cgroup`, with the cgroup file systems mounted under `cgroup_root` (/sys/fs/cgroup);
// nothing when no limit is set. Separate for the tests.
std::optional<MemoryLimit> cgroup_memory_room(const std::filesystem::path& proc_cgroup,
                                              const std::filesystem::path& cgroup_root);

// Throws InputError(where, ...) when `needed` exceeds memory_limit(): the estimate, the limit
// by name, and the largest part with what to reduce. Remembers that advice for
// out_of_memory_message().
void check_memory(const MemoryEstimate& needed, const std::string& where, const std::string& what);

// For a std::bad_alloc: memory ran out, and what to reduce (the largest part of the last
// estimate checked, or the usual suspects).
std::string out_of_memory_message();

}  // namespace ewhflex
