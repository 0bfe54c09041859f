#include "run_simulations.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "memory_estimate.hpp"
#include "rank_tallies.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "type_simulation.hpp"
#include "work_split.hpp"

namespace ewhflex {

RunTallies run_simulations(const Scenario& s, const Inputs& in, const SimulationJobs& jobs) {
    const std::size_t types = jobs.types.size();
    const std::size_t months = s.run().months.size();
    const int replicas = replicas_used(s.run());
    const bool events = !jobs.events.empty();
    RunTallies out{
        ConditionTallies(types, months),
        std::vector<ConditionTallies>(std::size_t(replicas), ConditionTallies(types, months))};
    // With events every rank runs a share of every type, in type order, so that the types'
    // event tallies can be summed one type at a time (work_split.hpp).
    const std::vector<Piece> pieces =
        events ? rank_pieces_of_every_type(types, heater_blocks(s.run()), jobs.rank, jobs.ranks)
               : rank_pieces(types, heater_blocks(s.run()), jobs.rank, jobs.ranks);
    SimulationCache* cache = jobs.ranks == 1 ? jobs.cache : nullptr;  // pieces are whole types
    // Without events every piece runs at once. A type's event tallies are large (events x
    // minutes x replicas), so with events the pieces run in waves of as many as memory allows
    // (memory_estimate.cpp), and each wave's events are handed on in type order after it.
    const std::size_t wave =
        events ? std::size_t(event_types_in_flight(s, in, tbb::this_task_arena::max_concurrency()))
               : std::max<std::size_t>(pieces.size(), 1);
    std::vector<std::optional<TypeTallies>> slots(std::min(wave, pieces.size()));
    std::atomic<int> done{0};
    for (std::size_t first = 0; first < pieces.size(); first += wave) {
        const std::size_t count = std::min(wave, pieces.size() - first);
        tbb::parallel_for(std::size_t(0), count, [&](std::size_t i) {
            const Piece& piece = pieces[first + i];
            const SubaggregateType& type = jobs.types[piece.type];
            const std::string key = cache ? type_key(s, in, type) : std::string();
            std::optional<TypeTallies>& slot = slots[i];
            if (cache) slot = cache->find(key);
            if (!slot) {
                slot = simulate_type(s, in, type, jobs.set_points, jobs.events, jobs.draws,
                                     jobs.kernel, piece.blocks, jobs.cancel);
                if (cache) cache->insert(key, *slot);
            }
            out.total.set_type(piece.type, slot->total);
            for (int rep = 0; rep < replicas; ++rep)
                out.replicas[std::size_t(rep)].set_type(piece.type,
                                                        slot->replicas[std::size_t(rep)]);
            if (!events) slot.reset();  // nothing left to hand on
            const int finished = ++done;
            if (jobs.on_piece_done) jobs.on_piece_done(finished, int(pieces.size()));
        });
        // Every piece of the wave ran. Reading the count also orders this thread after every
        // task in a way ThreadSanitizer sees: Debian's libtbb is not instrumented, so TBB's
        // own join is not.
        if (done.load(std::memory_order_acquire) != int(first + count))
            throw std::logic_error("run_simulations: not every simulation piece was run");
        for (std::size_t i = 0; i < count; ++i) {
            if (slots[i]) {
                // One message per type, in type order on every rank.
                if (jobs.ranks > 1) sum_to_root(slots[i]->event_replica);
                if (jobs.rank == 0 && jobs.on_type_events)
                    jobs.on_type_events(pieces[first + i].type, slots[i]->event_replica);
            }
            slots[i].reset();
        }
    }
    if (jobs.ranks > 1) {
        sum_to_root(out.replicas);
        if (jobs.rank != 0) return out;
        // The full sample is the sum of its replicas (simulation.hpp), in exact integers.
        out.total = ConditionTallies(types, months);
        for (const ConditionTallies& replica : out.replicas) out.total.add(replica);
    }
    return out;
}

}  // namespace ewhflex
