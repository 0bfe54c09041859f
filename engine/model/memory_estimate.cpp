#include "memory_estimate.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "activation.hpp"
#include "activation_table.hpp"
#include "condition_kinds.hpp"
#include "demand_table.hpp"
#include "dispatch_table.hpp"
#include "input_error.hpp"
#include "products.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "simulation.hpp"
#include "type_fleet.hpp"

namespace ewhflex {
namespace {

// Fixed costs: the program, TBB, the inputs and the T_0^min pass (L profiles x 96 quarters,
// the top 1 % kept per quarter).
constexpr std::uint64_t BASELINE_BYTES = 64ull << 20;
// One worker's heater block, draws and households (measured: well under 4 MB).
constexpr std::uint64_t PER_THREAD_BYTES = 4ull << 20;

// In double: the product of a few counts read from files must not wrap around.
double conditions(const Scenario& s) {
    return double(s.run().months.size()) * OPERATING_CONDITIONS;
}

double types(const Inputs& in) {
    return double(in.zones.size()) * double(in.classes.size());
}

// One type's event tallies, every replica and month: two int64 counts per event minute.
double event_tally_bytes(const Scenario& s) {
    double minutes = 0.0;
    for (const EventSpec& e : scenario_events(s.activation())) minutes += e.length_min();
    return double(replicas_used(s.run())) * double(s.run().months.size()) *
           (minutes * 2 * sizeof(std::int64_t) +
            double(scenario_events(s.activation()).size()) * sizeof(EventTally));
}

// The event tallies alive while `in_flight` types run on `threads` threads: each type's
// result and, in the worst case, a worker's copy for every thread in each of them.
double events_in_flight_bytes(const Scenario& s, int in_flight, int threads) {
    return double(in_flight) * (double(threads) + 1) * event_tally_bytes(s);
}

// A whole number in a one-line file (cgroup files), or nothing ("max", missing).
std::optional<std::uint64_t> read_number(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::uint64_t value = 0;
    if (in >> value) return value;
    return std::nullopt;
}

// The integer tallies of one type and one replica set: every condition's, and the battery's
// counts of each month's base (docs/model.md §22).
double tally_bytes(const Scenario& s) {
    return conditions(s) * double(sizeof(ConditionTally)) +
           double(s.run().months.size()) * double(sizeof(BatteryTally));
}

std::uint64_t saturated(double bytes) {
    return bytes >= 1.8e19 ? UINT64_MAX : std::uint64_t(bytes);
}

}  // namespace

std::uint64_t estimated_cached_bytes(const Scenario& s, const Inputs& in) {
    const double replicas = replicas_used(s.run());
    return saturated(types(in) * ((replicas + 1) * tally_bytes(s) + event_tally_bytes(s)));
}

std::uint64_t MemoryEstimate::total() const {
    double sum = 0.0;
    for (const MemoryPart& p : parts) sum += p.bytes;
    return saturated(sum);
}

const MemoryPart& MemoryEstimate::largest() const {
    return *std::max_element(
        parts.begin(), parts.end(),
        [](const MemoryPart& a, const MemoryPart& b) { return a.bytes < b.bytes; });
}

int event_types_in_flight(const Scenario& s, const Inputs& in, int threads) {
    const auto limit = memory_limit();
    const double budget = double(limit ? limit->bytes : 4ull << 30) / 4;
    int n = std::max(1, std::min(threads, int(types(in))));
    while (n > 1 && events_in_flight_bytes(s, n, threads) > budget) --n;
    return n;
}

MemoryEstimate run_memory_estimate(const Scenario& s, const Inputs& in, int threads) {
    const double replicas = replicas_used(s.run());
    const double p = threads;
    MemoryEstimate e;
    e.parts.push_back({fmt::format("the program and its {} threads", threads), "fewer --threads",
                       double(BASELINE_BYTES) + p * double(PER_THREAD_BYTES)});
    // Tallies of every type (full sample and replicas), one more copy per type being
    // simulated (<= threads), each worker's own replica tallies.
    e.parts.push_back({fmt::format("the tallies of {} types (zones x classes) x {} months x {} "
                                   "replica sets",
                                   types(in), s.run().months.size(), replicas + 1),
                       "fewer run.replicas, months, zones or classes",
                       (replicas + 1) * tally_bytes(s) * (2 * types(in) + 2 * p)});
    // The area profiles of the full sample and the replicas, 1440 doubles per (area, month,
    // condition).
    e.parts.push_back(
        {fmt::format("the profiles of {} areas x {} months x {} replica sets", s.run().areas.size(),
                     s.run().months.size(), replicas + 1),
         "fewer run.areas, months or run.replicas",
         (replicas + 1) * double(s.run().areas.size()) * conditions(s) * 1440 * 8 * 2});
    // Events: the tallies of the types in flight, and the area sums in double (full sample,
    // base and event, and a deviation per replica).
    if (s.activation().present)
        e.parts.push_back(
            {fmt::format("the event tallies of {} events x {} months x {} replicas",
                         scenario_events(s.activation()).size(), s.run().months.size(), replicas),
             "fewer events (activation.start_min or a larger activation.start_step_min, "
             "activation.windows_min, activation.directions), run.replicas or months",
             events_in_flight_bytes(s, event_types_in_flight(s, in, threads), threads) +
                 double(s.run().areas.size()) * event_tally_bytes(s) * (replicas + 2) /
                     (2 * replicas)});
    // Dispatches: one month's fleets of every type (households, base states and the sparse
    // flows of two days: a heater draws in about daily_volume / mean flow minutes a day), the
    // states of the candidates of a pass over the largest area and of the firm bid's kept
    // pass, and that pass's draws laid out minute by minute over its controlled minutes (a
    // start per block and minute, a lane and a flow per draw; docs/model.md §20).
    if (s.dispatch().present) {
        const double draw_minutes =
            s.demand().daily_volume_l /
                (0.5 * (s.demand().draw_min_flow_lpm + s.demand().draw_max_flow_lpm)) +
            s.demand().draw_max_duration_min;
        int controlled_min = 0;
        bool capped = s.dispatch().dispatch_rebound_cap >= 0.0;
        for (int w : s.dispatch().dispatch_windows_min)
            controlled_min = std::max(controlled_min, w);
        for (const Product& product : in.products) {
            controlled_min = std::max(controlled_min, product.window_min);
            capped = capped || product.rebound_cap >= 0.0;
        }
        if (capped) controlled_min += s.dispatch().dispatch_horizon_min;
        const double window_draws =
            controlled_min * (double(sizeof(std::uint32_t)) / kernels::BLOCK_HEATERS +
                              draw_minutes / 1440.0 * (sizeof(std::uint8_t) + sizeof(float)));
        const double per_heater =
            double(sizeof(FleetBlock)) / kernels::BLOCK_HEATERS +
            2 * draw_minutes * double(sizeof(SparseFlow)) +
            8 * double(sizeof(kernels::ThermalBlock)) / kernels::BLOCK_HEATERS + window_draws;
        e.parts.push_back({fmt::format("the dispatch fleets of {} types x {} heaters", types(in),
                                       s.run().heaters),
                           "fewer run.heaters, zones or classes",
                           double(types(in)) * double(s.run().heaters) * per_heater});
    }
    return e;
}

std::uint64_t estimated_run_bytes(const Scenario& s, const Inputs& in, int threads) {
    return run_memory_estimate(s, in, threads).total();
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

std::optional<MemoryLimit> cgroup_memory_room(const std::filesystem::path& proc_cgroup,
                                              const std::filesystem::path& cgroup_root) {
    std::optional<MemoryLimit> tightest;
    const auto consider = [&](const std::filesystem::path& dir, const char* limit_file,
                              const char* usage_file) {
        // From the process's cgroup up to the root: a parent's limit binds its children too.
        for (std::filesystem::path d = dir;; d = d.parent_path()) {
            const auto limit = read_number(cgroup_root / d.relative_path() / limit_file);
            const auto usage = read_number(cgroup_root / d.relative_path() / usage_file);
            if (limit && *limit < (1ull << 62)) {  // v1 writes "no limit" as ~2^63
                const std::uint64_t room = usage && *usage < *limit ? *limit - *usage : 0;
                if (!tightest || room < tightest->bytes)
                    tightest = MemoryLimit{
                        room, fmt::format("the cgroup limit {} of {}", limit_file, d.string())};
            }
            if (d == d.parent_path() || d.empty()) break;
        }
    };
    std::ifstream cgroups(proc_cgroup);
    std::string line;
    while (std::getline(cgroups, line)) {  // "ID:CONTROLLERS:PATH"
        const auto first = line.find(':'), second = line.find(':', first + 1);
        if (first == std::string::npos || second == std::string::npos) continue;
        const std::string controllers = line.substr(first + 1, second - first - 1);
        const std::filesystem::path path = line.substr(second + 1);
        if (controllers.empty())
            consider(path, "memory.max", "memory.current");  // v2: the unified hierarchy
        else if (("," + controllers + ",").find(",memory,") != std::string::npos)
            consider(std::filesystem::path("/memory") / path.relative_path(),
                     "memory.limit_in_bytes", "memory.usage_in_bytes");
    }
    return tightest;
}

std::optional<MemoryLimit> memory_limit() {
    std::optional<MemoryLimit> tightest;
    const auto take = [&tightest](std::optional<MemoryLimit> l) {
        if (l && (!tightest || l->bytes < tightest->bytes)) tightest = std::move(l);
    };
    if (const auto available = available_memory_bytes())
        take(MemoryLimit{*available, "MemAvailable of /proc/meminfo"});
    // The process's own limits count what it has already mapped (/proc/self/statm: total
    // and data pages).
    const auto rlimit_room = [](int resource, int statm_field, const char* name) {
        struct rlimit l {};
        if (::getrlimit(resource, &l) != 0 || l.rlim_cur == RLIM_INFINITY)
            return std::optional<MemoryLimit>();
        std::ifstream statm("/proc/self/statm");
        std::uint64_t pages = 0, field = 0;
        for (int i = 0; i <= statm_field && statm >> field; ++i) pages = field;
        const std::uint64_t used = pages * std::uint64_t(::sysconf(_SC_PAGESIZE));
        return std::optional<MemoryLimit>(
            MemoryLimit{l.rlim_cur > used ? l.rlim_cur - used : 0, name});
    };
    take(rlimit_room(RLIMIT_AS, 0, "RLIMIT_AS (ulimit -v)"));
    take(rlimit_room(RLIMIT_DATA, 5, "RLIMIT_DATA (ulimit -d)"));
    take(cgroup_memory_room("/proc/self/cgroup", "/sys/fs/cgroup"));
    return tightest;
}

namespace {
std::string last_advice;  // set by check_memory on the main thread, read on bad_alloc
}

void check_memory(const MemoryEstimate& needed, const std::string& where, const std::string& what) {
    const MemoryPart& largest = needed.largest();
    const auto gib = [](double bytes) { return bytes / double(1ull << 30); };
    last_advice = fmt::format(
        "the largest part of the estimate is {} (about {:.2f} GiB): "
        "expected {}",
        largest.what, gib(largest.bytes), largest.reduce);
    const auto limit = memory_limit();
    if (limit && needed.total() > limit->bytes)
        throw InputError(where, 0, 0,
                         fmt::format("{} would need about {:.2f} GiB of memory, more than the "
                                     "{:.2f} GiB that {} leaves; {}",
                                     what, gib(double(needed.total())), gib(double(limit->bytes)),
                                     limit->name, last_advice));
}

std::string out_of_memory_message() {
    return "memory ran out (std::bad_alloc); " +
           (last_advice.empty() ? std::string("expected smaller data tables or a smaller "
                                              "run: fewer heaters, replicas, months, areas "
                                              "or events")
                                : last_advice) +
           ", or more memory for the process (ulimit -v, the cgroup's memory.max)";
}

}  // namespace ewhflex
