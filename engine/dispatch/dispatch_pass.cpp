#include "dispatch_pass.hpp"

#include <tbb/cache_aligned_allocator.h>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "cancel.hpp"
#include "parallel_items.hpp"
#include "window_flows.hpp"

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

double fleet_power_mw(const ControlledFleet& fleet, std::span<const std::int64_t> on_per_type) {
    double p = 0.0;
    for (std::size_t k = 0; k < fleet.types.size(); ++k)
        p += fleet.types[k].weight_mw * double(on_per_type[k]);
    return p;
}

namespace {

// The controller's temperature bins of theta = T - T_sp (kernels::ControllerBins, where the
// kernels bin each heater): fine over [-16, 16) degC, where the tanks of a fleet mostly are
// (about 2 heaters of each type a bin on average there, from 64 to 1024 bins: finer makes the
// crossing bin's heaters fewer, a histogram beyond L2 costs more than it saves), 1 degC wide
// below (from -64) and above (to 32). The bins before the one where the target is crossed are
// switched whole and only that bin's heaters are ranked, so a minute costs a pass over the
// heaters, not a sort of them. A bin follows theta's order, so this ranks as a sort would.
struct Bins {
    Bins(long heaters, std::size_t types)
        : fine(int(std::clamp<unsigned long>(
              std::bit_ceil((unsigned long)(heaters) / (2 * types) + 1), 64, 1024))),
          count(kernels::CONTROLLER_BINS_BELOW + fine + kernels::CONTROLLER_BINS_ABOVE) {}
    int fine, count;
};

// A heater's code of the minute as the kernels write it (kernels::ControllerBins): its entry in
// the histograms (Stats::hist). `action`'s code for a bin of type k is that of a heater of the
// type it may switch there; the entry after every type's holds the heaters it may not switch.
inline std::uint32_t code_of(const Bins& bins, std::size_t k, int action, int bin) {
    const std::size_t side = action > 0 ? 0 : 1;
    return std::uint32_t((k * 2 + side) * std::size_t(bins.count) + std::size_t(bin));
}
inline std::uint32_t unswitchable_code(const Bins& bins, std::size_t types) {
    return std::uint32_t(2 * types * std::size_t(bins.count));
}

// The lanes of a block whose code `select` takes, as bits: the comparisons in a loop the
// compiler vectorizes, into bytes of 0 or 1, each eight packed into their bits by one multiply.
// Lanes past a block's active heaters have the unswitchable code, which no selection takes.
template <class Select>
inline std::uint64_t lanes_where(const std::uint32_t* codes, const Select& select) {
    alignas(16) std::uint8_t hit[BLOCK_HEATERS];
    for (int i = 0; i < BLOCK_HEATERS; ++i) hit[i] = std::uint8_t(select(codes[i]));
    std::uint64_t bits = 0;
    for (int j = 0; j < BLOCK_HEATERS / 8; ++j) {
        std::uint64_t eight;
        std::memcpy(&eight, hit + 8 * j, 8);
        bits |= ((eight * 0x0102040810204080ull) >> 56) << (8 * j);
    }
    return bits;
}

// One block of the controlled fleet.
struct BlockRef {
    std::size_t type;  // position in ControlledFleet::types
    const FleetBlock* block;
};

// What the controller reads off the states each minute, per type: heaters on, on below T_max,
// and the histograms over bins of those it may switch on and off.
struct Stats {
    Stats(std::size_t types, const Bins& b)
        : bins(b),
          on(types),
          on_below_max(types),
          can_on(types),
          can_off(types),
          hist(std::size_t(unswitchable_code(b, types)) + 1) {
        // The kernels form the codes in float lanes (kernels::ControllerBins).
        if (hist.size() > std::size_t(1) << 24)
            throw std::length_error("dispatch: " + std::to_string(types) +
                                    " types need more histogram entries than 2^24");
    }
    Bins bins;
    std::vector<std::int64_t> on, on_below_max, can_on, can_off;
    // [(type * 2 + off_or_on) * bins + bin]: per type, the heaters off that may switch on, then
    // those on that may switch off (a heater is one or the other: one increment each). A
    // type's bins side by side: the pass's blocks come type by type, so a block's increments
    // fall in the few cache lines of its type's occupied bins, which the blocks before it
    // used too. The last entry (unswitchable_code) counts the heaters the controller may not
    // switch, and is never read.
    std::vector<std::int32_t> hist;
    // The heaters of type k in `bin` that `action` may switch.
    std::int32_t in_bin(int action, std::size_t k, int bin) const {
        return hist[code_of(bins, k, action, bin)];
    }

    // The kernel's codes (each heater's entry in the histograms) and counts of the block, in
    // its instruction set, then the histogram's increments, a load and an add each.
    void count(std::size_t k, const FleetType& t, const kernels::ThermalBlock& st, int active,
               std::uint32_t* codes, const kernels::Kernel& kernel) {
        const kernels::ControllerBins b{t.theta_max,
                                        t.theta_lo,
                                        bins.fine,
                                        code_of(bins, k, +1, 0),
                                        code_of(bins, k, -1, 0),
                                        unswitchable_code(bins, on.size())};
        const kernels::ControllerCounts n = kernel.controller_codes(st, active, b, codes);
        for (int i = 0; i < active; ++i) ++hist[codes[i]];
        on[k] += n.on;
        on_below_max[k] += n.on_below_max;
        can_on[k] += n.may_on;
        can_off[k] += n.may_off;
    }
    // this = other (the first thread's part: the arrays swapped) or this += other, and other
    // back to zero for the next minute (exact integers: the order of the threads' parts does
    // not matter).
    void take(Stats& o, bool first) {
        auto move = [first](auto& to, auto& from) {
            if (first) to.swap(from);
            for (std::size_t i = 0; i < to.size(); ++i) {
                if (!first) to[i] += from[i];
                from[i] = 0;
            }
        };
        move(on, o.on);
        move(on_below_max, o.on_below_max);
        move(can_on, o.can_on);
        move(can_off, o.can_off);
        move(hist, o.hist);
    }
    void clear() {
        for (auto* v : {&on, &on_below_max, &can_on, &can_off}) std::fill(v->begin(), v->end(), 0);
        std::fill(hist.begin(), hist.end(), 0);
    }
};

// A heater of the crossing bin as one integer whose order is the controller's priority
// order: theta's order (reversed to switch off, hottest first) above the heater's position
// in the pass's blocks, which follow type, then heater index. theta + 0 turns -0 into +0, which
// the float comparison of the rule treats as equal.
inline std::uint64_t priority_key(int action, float theta, std::size_t block, int lane) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(theta + 0.0f);
    const std::uint32_t ordered = bits & 0x80000000u ? ~bits : bits | 0x80000000u;
    const std::uint64_t rank = action > 0 ? ordered : ~ordered;
    return rank << 32 | std::uint64_t(block) << 6 | std::uint64_t(lane);
}
inline std::size_t key_block(std::uint64_t key) {
    return std::size_t((key & 0xffffffffu) >> 6);
}

// One candidate's state through the pass and the controller's decision of the current minute.
struct Working {
    // `states`: the candidate's per block at the pass's first minute.
    Working(CandidateTrace t, std::vector<kernels::ThermalBlock> states, std::size_t types,
            const Bins& bins)
        : trace(std::move(t)),
          state(std::move(states)),
          marks(state.size(), 0),
          codes(state.size() * BLOCK_HEATERS),
          stats(types, bins),
          switched(types) {}
    CandidateTrace trace;
    // From this minute on the controller no longer switches: the base from 0, a bid from the
    // window's end under free release, never under a cap.
    int free_from = 0;
    std::vector<kernels::ThermalBlock> state;
    std::vector<std::uint64_t> marks;  // lanes of the crossing bin switched this minute
    std::vector<std::uint32_t> codes;  // [block * 64 + lane]: code_of from the last count
    Stats stats;
    bool alive = true;
    int action = 0;    // +1 switch on, -1 switch off, 0 leave
    int crossing = 0;  // heaters in bins before it (in the action's order) are switched
    bool gather = false;
    double gap_threshold = 0.0;  // the minute's gap is s (P - P_base) - threshold
    std::vector<std::int64_t> switched;
};

// Blocks whose crossing-bin lanes gather() finds before it reads their temperatures.
constexpr std::size_t GATHER_RUN_BLOCKS = 16;

class Pass {
  public:
    Pass(const ControlledFleet& fleet, const PassPlan& plan, std::vector<CandidateTrace> traces,
         bool stop_on_fail, const kernels::Kernel& kernel)
        : fleet_(fleet), plan_(plan), kernel_(kernel), stop_on_fail_(stop_on_fail) {
        for (std::size_t k = 0; k < fleet.types.size(); ++k)
            for (const FleetBlock& b : fleet.types[k].fleet->blocks())
                if (fleet.replica < 0 || b.replica == fleet.replica) blocks_.push_back({k, &b});
        start_ = fleet.types.front().fleet->cursor();
        long heaters = 0;
        for (const BlockRef& b : blocks_) heaters += b.block->households.active_heaters;
        bins_ = Bins(heaters, fleet.types.size());
        for (CandidateTrace& t : traces) {
            if (!t.state.empty()) {
                continue_from_states(std::move(t));
                continue;
            }
            std::vector<kernels::ThermalBlock> states;
            states.reserve(blocks_.size());
            for (const BlockRef& b : blocks_) {
                kernels::ThermalBlock& st = states.emplace_back(b.block->state);
                // Episodes from the start on, for the cold shares of the dispatch.
                std::fill(std::begin(st.episodes), std::end(st.episodes), 0.0f);
                std::fill(std::begin(st.cold_episodes), std::end(st.cold_episodes), 0.0f);
            }
            work_.emplace_back(std::move(t), std::move(states), fleet.types.size(), bins_);
            Working& w = work_.back();
            w.free_from = !w.trace.controlled      ? 0
                          : plan.rebound_cap < 0.0 ? std::min(plan.window, plan.length)
                                                   : plan.length;
        }
        counts_.resize(fleet.types.size());
        int controlled_minutes = 0;
        for (const Working& w : work_)
            controlled_minutes = std::max(controlled_minutes, std::min(w.free_from, plan.length));
        std::vector<const FleetBlock*> blocks;
        for (const BlockRef& b : blocks_) blocks.push_back(b.block);
        flows_.emplace(blocks, start_, controlled_minutes);
    }

    std::vector<CandidateTrace> run() {
        count_stats();
        for (int t = 0; t < plan_.length; ++t) {
            bool any = false;
            for (Working& w : work_)
                if (controlled(w, t)) {
                    decide(w, t);
                    any = any || w.alive;
                }
            if (!any) break;
            gather(t);
            step(t);
        }
        // The candidates the controller no longer switches, to the pass's end, grouped by the
        // minute they were left at.
        std::map<int, std::vector<Working*>> free;
        for (Working& w : work_)
            if (w.alive && int(w.trace.power_mw.size()) < plan_.length)
                free[int(w.trace.power_mw.size())].push_back(&w);
        for (const auto& [from, group] : free) step_free(group, from);
        std::vector<CandidateTrace> out;
        for (Working& w : work_) {
            finish(w);
            out.push_back(std::move(w.trace));
        }
        return out;
    }

  private:
    // A trace that an earlier pass stepped to its last minute, with its states: stepped on
    // from there without the controller, its episodes counted on from its states.
    void continue_from_states(CandidateTrace t) {
        if (t.state.size() != blocks_.size() || plan_.rebound_cap >= 0.0 ||
            int(t.power_mw.size()) < plan_.window || int(t.power_mw.size()) > plan_.length)
            throw std::logic_error(
                "run_pass: a trace continued from its states needs one state per block (" +
                std::to_string(t.state.size()) + " of " + std::to_string(blocks_.size()) +
                "), free release and its window stepped (" + std::to_string(t.power_mw.size()) +
                " minutes of " + std::to_string(plan_.window) + ")");
        t.episodes = t.cold_episodes = t.heat_mwh = 0.0;  // formed again from the states
        std::vector<kernels::ThermalBlock> states = std::move(t.state);
        work_.emplace_back(std::move(t), std::move(states), fleet_.types.size(), bins_);
        work_.back().free_from = 0;
    }

    // Whether minute t of the candidate is stepped minute by minute, under the controller.
    static bool controlled(const Working& w, int t) { return w.alive && t < w.free_from; }

    using Scratch = std::vector<float, xsimd::aligned_allocator<float, 64>>;
    struct ThreadScratch {
        Scratch rows = Scratch(std::size_t(MINUTES_PER_DAY) * BLOCK_HEATERS, 0.0f);
        std::vector<std::int32_t> on = std::vector<std::int32_t>(MINUTES_PER_DAY, 0);
        std::vector<kernels::BlockCondition> conditions;
        std::vector<Stats> stats;
        std::vector<std::vector<std::uint64_t>> contenders;
        // step_free's: dense rows of the dispatch day, on counts per candidate of the group and
        // dispatch-day minute, and the heaters on per (candidate, type, minute since `from`).
        Scratch day_rows;
        std::vector<std::int32_t> day_on;
        std::vector<std::int64_t> free_on;
    };
    ThreadScratch& scratch() {
        ThreadScratch& s = scratch_.local();
        if (s.stats.empty()) {
            for (std::size_t c = 0; c < work_.size(); ++c)
                s.stats.emplace_back(fleet_.types.size(), bins_);
            s.contenders.resize(work_.size());
        }
        return s;
    }

    // f(block index) for every block, in parallel; a task takes 8 blocks at least, so that a
    // small fleet's minute is not spent handing out tasks.
    template <class F>
    void for_each_block(const F& f) {
        parallel_items(blocks_.size(), 8, f);
    }

    // Stats of every live candidate from its states, summed over the threads.
    void count_stats() {
        for_each_block([&](std::size_t b) {
            ThreadScratch& s = scratch();
            for (std::size_t c = 0; c < work_.size(); ++c)
                if (controlled(work_[c], 0)) count_block(c, b, s);
        });
        reduce_stats();
    }
    void count_block(std::size_t c, std::size_t b, ThreadScratch& s) {
        const BlockRef& ref = blocks_[b];
        s.stats[c].count(ref.type, fleet_.types[ref.type], work_[c].state[b],
                         ref.block->households.active_heaters,
                         work_[c].codes.data() + b * BLOCK_HEATERS, kernel_);
    }
    void reduce_stats() {
        for (std::size_t c = 0; c < work_.size(); ++c) {
            bool first = true;
            for (ThreadScratch& s : scratch_) {
                if (s.stats.empty()) continue;
                work_[c].stats.take(s.stats[c], first);
                first = false;
            }
            if (first) work_[c].stats.clear();
        }
    }

    double gap(const Working& w, double power, int t) const {
        return plan_.sign * (power - plan_.base_mw[std::size_t(t)]) - w.gap_threshold;
    }
    // Whether the gap after the switches so far is at least 0, by the exact fleet power
    // (fleet_power_mw), which is formed only when a running estimate of it, off by rounding
    // alone, is too close to 0 to tell.
    bool target_met(const Working& w, int action, int t, double estimate) {
        const double g = gap(w, estimate, t);
        const double margin = 1e-9 * (std::abs(estimate) + std::abs(w.trace.bid) + 1.0);
        if (g > margin) return true;
        if (g < -margin) return false;
        return gap(w, power_with(w, action), t) >= 0.0;
    }
    double power_with(const Working& w, int action) {
        for (std::size_t k = 0; k < w.switched.size(); ++k)
            counts_[k] = w.stats.on[k] + action * w.switched[k];
        return fleet_power_mw(fleet_, counts_);
    }

    // The controller's decision for minute t (docs/model.md §20), up to the crossing bin.
    void decide(Working& w, int t) {
        std::fill(w.switched.begin(), w.switched.end(), 0);
        w.action = 0;
        w.gather = false;
        const double base = plan_.base_mw[std::size_t(t)];
        const double before_power = fleet_power_mw(fleet_, w.stats.on);
        w.trace.limit_mw.push_back(limit(w, base));
        const bool in_window = t < plan_.window;
        const bool capped = !in_window && plan_.rebound_cap >= 0.0;
        if (w.trace.controlled && (in_window || capped)) {
            w.gap_threshold = in_window ? w.trace.bid : -plan_.rebound_cap * w.trace.bid;
            const double g = gap(w, before_power, t);
            // Short of the target: switch toward it until it is met. Past it (in the window
            // only): switch back while the target stays met.
            if (g < 0.0)
                walk_bins(w, t, plan_.sign, true);
            else if (g > 0.0 && in_window)
                walk_bins(w, t, -plan_.sign, false);
        }
    }

    // Whole bins in priority order while the target stays unmet (`deficit`) or met (excess).
    void walk_bins(Working& w, int t, int action, bool deficit) {
        w.action = action;
        const std::size_t types = fleet_.types.size();
        const int count = bins_.count;
        double estimate = fleet_power_mw(fleet_, w.stats.on);
        for (int i = 0; i < count; ++i) {
            const int bin = action > 0 ? i : count - 1 - i;
            double added = 0.0;
            for (std::size_t k = 0; k < types; ++k) {
                const std::int32_t n = w.stats.in_bin(action, k, bin);
                w.switched[k] += n;
                added += fleet_.types[k].weight_mw * n;
            }
            if (added == 0.0) continue;
            estimate += action * added;
            if (target_met(w, action, t, estimate) == deficit) {
                for (std::size_t k = 0; k < types; ++k)
                    w.switched[k] -= w.stats.in_bin(action, k, bin);
                w.crossing = bin;
                w.gather = true;
                return;
            }
        }
        w.crossing = action > 0 ? count : -1;  // every switchable heater
    }

    // The crossing bins' heaters, sorted in priority order and switched one by one.
    void gather(int t) {
        bool needed = false;
        for (const Working& w : work_) needed = needed || (controlled(w, t) && w.gather);
        if (needed) {
            // A run of blocks at a time: the codes (read in order) say which lanes are in the
            // crossing bin, their temperatures are prefetched, and only then read for the keys;
            // read at once, each block's would be a miss to memory at N = 10^5.
            const std::size_t runs = (blocks_.size() + GATHER_RUN_BLOCKS - 1) / GATHER_RUN_BLOCKS;
            parallel_items(runs, 1, [&](std::size_t run) {
                ThreadScratch& s = scratch();
                const std::size_t first = run * GATHER_RUN_BLOCKS;
                const std::size_t last = std::min(blocks_.size(), first + GATHER_RUN_BLOCKS);
                std::uint64_t hits[GATHER_RUN_BLOCKS];
                for (std::size_t c = 0; c < work_.size(); ++c) {
                    const Working& w = work_[c];
                    if (!controlled(w, t) || !w.gather) continue;
                    for (std::size_t b = first; b < last; ++b) {
                        const std::uint32_t want =
                            code_of(bins_, blocks_[b].type, w.action, w.crossing);
                        const std::uint64_t lanes =
                            lanes_where(w.codes.data() + b * BLOCK_HEATERS,
                                        [want](std::uint32_t code) { return code == want; });
                        hits[b - first] = lanes;
                        for (std::uint64_t left = lanes; left != 0; left &= left - 1)
                            __builtin_prefetch(w.state[b].theta_c + std::countr_zero(left));
                    }
                    for (std::size_t b = first; b < last; ++b) {
                        const float* theta = w.state[b].theta_c;
                        for (std::uint64_t lanes = hits[b - first]; lanes != 0;
                             lanes &= lanes - 1) {
                            const int i = std::countr_zero(lanes);
                            s.contenders[c].push_back(priority_key(w.action, theta[i], b, i));
                        }
                    }
                }
            });
        }
        for (std::size_t c = 0; c < work_.size(); ++c) {
            Working& w = work_[c];
            if (!controlled(w, t)) continue;
            if (w.gather) switch_crossing(w, c);
            settle(w);
        }
    }

    // The crossing bin's heaters switched in priority order: a radix selection on their keys,
    // 256 buckets of the highest bits in which they differ, each bucket before the crossing one
    // switched whole as walk_bins does, then the crossing bucket's heaters taken alone, until a
    // few are left to switch one by one. A minute costs a few passes over the bin, not a sort.
    void switch_crossing(Working& w, std::size_t c) {
        std::vector<std::uint64_t>& keys = keys_;
        keys.clear();
        for (ThreadScratch& s : scratch_) {
            if (s.contenders.empty()) continue;
            keys.insert(keys.end(), s.contenders[c].begin(), s.contenders[c].end());
            s.contenders[c].clear();
        }
        const int a = w.action;
        const bool deficit = a == plan_.sign;
        const int t = int(w.trace.power_mw.size());
        const std::size_t types = fleet_.types.size();
        std::size_t size = keys.size();
        while (size > 32) {
            const auto [lo, hi] = std::minmax_element(keys.begin(), keys.begin() + long(size));
            const int shift = std::max(0, int(std::bit_width(*lo ^ *hi)) - 8);
            bucket_counts_.assign(256 * types, 0);
            for (std::size_t i = 0; i < size; ++i)
                ++bucket_counts_[((keys[i] >> shift) & 255) * types +
                                 blocks_[key_block(keys[i])].type];
            double estimate = power_with(w, a);
            int crossing = 256;
            for (int bucket = 0; bucket < 256; ++bucket) {
                const std::int32_t* n = bucket_counts_.data() + std::size_t(bucket) * types;
                double added = 0.0;
                for (std::size_t k = 0; k < types; ++k) {
                    w.switched[k] += n[k];
                    added += fleet_.types[k].weight_mw * n[k];
                }
                if (added == 0.0) continue;
                estimate += a * added;
                if (target_met(w, a, t, estimate) == deficit) {
                    for (std::size_t k = 0; k < types; ++k) w.switched[k] -= n[k];
                    crossing = bucket;
                    break;
                }
            }
            std::size_t kept = 0;
            for (std::size_t i = 0; i < size; ++i) {
                const std::uint64_t key = keys[i];
                const int bucket = int((key >> shift) & 255);
                if (bucket < crossing)
                    w.marks[key_block(key)] |= std::uint64_t(1) << (key & 63);
                else if (bucket == crossing)
                    keys[kept++] = key;
            }
            size = kept;
        }
        std::sort(keys.begin(), keys.begin() + long(size));
        double estimate = power_with(w, a);
        for (std::size_t i = 0; i < size; ++i) {
            const std::size_t block = key_block(keys[i]);
            const std::size_t type = blocks_[block].type;
            ++w.switched[type];
            estimate += a * fleet_.types[type].weight_mw;
            const bool met = target_met(w, a, t, estimate);
            if (!deficit && !met) {
                --w.switched[type];
                break;
            }
            w.marks[block] |= std::uint64_t(1) << (keys[i] & 63);
            if (deficit && met) break;
        }
    }

    // The minute's power after switching, and whether the bid held.
    void settle(Working& w) {
        const int t = int(w.trace.power_mw.size());
        const double power = power_with(w, w.action);
        w.trace.power_mw.push_back(power);
        if (!w.trace.controlled || t >= plan_.window || w.trace.failed_at >= 0) return;
        if (plan_.sign * (power - plan_.base_mw[std::size_t(t)]) < w.trace.bid) {
            w.trace.failed_at = t;
            if (stop_on_fail_) w.alive = false;
        }
    }

    // The most the fleet can deviate in the direction at this minute: up, every heater below
    // T_max on; down, every heater off but those on at or below T_lo.
    double limit(const Working& w, double base) {
        for (std::size_t k = 0; k < fleet_.types.size(); ++k)
            counts_[k] = plan_.sign > 0 ? w.stats.on_below_max[k] + w.stats.can_on[k]
                                        : w.stats.on[k] - w.stats.can_off[k];
        const double extreme = fleet_power_mw(fleet_, counts_);
        return plan_.sign > 0 ? extreme - base : base - extreme;
    }

    // Switches, steps minute t, and counts the next minute's stats, block by block.
    void step(int t) {
        const int m = start_ + t;
        const int offset = m >= MINUTES_PER_DAY ? MINUTES_PER_DAY : 0;
        const bool more = t + 1 < plan_.length;
        if (plan_.cancel) throw_if_cancelled(plan_.cancel);
        for_each_block([&](std::size_t b) {
            ThreadScratch& s = scratch();
            const BlockRef& ref = blocks_[b];
            const FleetType& type = fleet_.types[ref.type];
            s.conditions.clear();
            flows_->fill_row(t, b, s.rows.data() + std::size_t(m - offset) * BLOCK_HEATERS);
            for (std::size_t c = 0; c < work_.size(); ++c) {
                Working& w = work_[c];
                if (!controlled(w, t)) continue;
                kernels::ThermalBlock& st = w.state[b];
                if (w.action != 0) apply(w, b, st);
                s.conditions.push_back({&type.fleet->base(), &st, s.on.data()});
            }
            kernel_.step_block(ref.block->households, s.rows.data(), {m - offset, m - offset + 1},
                               s.conditions.data(), int(s.conditions.size()));
            if (more)
                for (std::size_t c = 0; c < work_.size(); ++c)
                    if (controlled(work_[c], t + 1)) count_block(c, b, s);
        });
        if (more) reduce_stats();
    }

    // Minutes [from, length) of candidates the controller no longer switches, block by block
    // as the kernels step a run (a call per day and block for the whole group, no stats): the
    // same bits as minute by minute, since call boundaries do not change them and the kernels'
    // on counts are the heaters on that Stats counts. The power limit is not formed there.
    void step_free(const std::vector<Working*>& group, int from) {
        const int first = start_ + from, last = start_ + plan_.length;  // dispatch-day minutes
        const std::size_t minutes = std::size_t(plan_.length - from), types = fleet_.types.size();
        const std::size_t per_candidate = types * minutes;
        for_each_block([&](std::size_t b) {
            ThreadScratch& s = scratch();
            if (s.day_rows.empty()) {
                s.day_rows.assign(std::size_t(DISPATCH_DAY_MINUTES) * BLOCK_HEATERS, 0.0f);
                s.day_on.assign(std::size_t(DISPATCH_DAY_MINUTES) * work_.size(), 0);
            }
            // Zero from the last call's sum below, or new.
            if (s.free_on.size() != per_candidate * group.size())
                s.free_on.assign(per_candidate * group.size(), 0);
            const BlockRef& ref = blocks_[b];
            float* rows = s.day_rows.data();
            ref.block->scatter(first, last, 0, rows);
            s.conditions.clear();
            for (std::size_t g = 0; g < group.size(); ++g) {
                std::int32_t* on = s.day_on.data() + g * DISPATCH_DAY_MINUTES;
                std::fill(on + first, on + last, 0);
                s.conditions.push_back(
                    {&fleet_.types[ref.type].fleet->base(), &group[g]->state[b], on});
            }
            ref.block->step(kernel_, rows, first, last, s.conditions);
            std::fill(rows + std::size_t(first) * BLOCK_HEATERS,
                      rows + std::size_t(last) * BLOCK_HEATERS, 0.0f);
            for (std::size_t g = 0; g < group.size(); ++g) {
                const std::int32_t* on = s.day_on.data() + g * DISPATCH_DAY_MINUTES + first;
                std::int64_t* counts = s.free_on.data() + g * per_candidate + ref.type * minutes;
                for (std::size_t m = 0; m < minutes; ++m) counts[m] += on[m];
            }
        });
        // Exact integers: the order of the threads' parts does not matter.
        std::vector<std::int64_t> counts(per_candidate * group.size(), 0);
        for (ThreadScratch& s : scratch_) {
            if (s.free_on.empty()) continue;
            for (std::size_t i = 0; i < counts.size(); ++i) {
                counts[i] += s.free_on[i];
                s.free_on[i] = 0;
            }
        }
        for (std::size_t g = 0; g < group.size(); ++g)
            for (std::size_t m = 0; m < minutes; ++m) {
                for (std::size_t k = 0; k < types; ++k)
                    counts_[k] = counts[g * per_candidate + k * minutes + m];
                group[g]->trace.power_mw.push_back(fleet_power_mw(fleet_, counts_));
            }
    }

    // The heaters of bins before the crossing one (in the action's order) that the action may
    // switch, and the crossing bin's that switch_crossing marked. The codes of a type's heaters
    // the action may switch are its bins in order (code_of), so the bins before the crossing
    // are one unsigned range of codes: [first, first + crossing) on, after the crossing to the
    // last bin off.
    void apply(Working& w, std::size_t b, kernels::ThermalBlock& st) {
        const std::uint64_t marks = w.marks[b];
        w.marks[b] = 0;
        const std::size_t k = blocks_[b].type;
        const std::uint32_t first =
            w.action > 0 ? code_of(bins_, k, +1, 0) : code_of(bins_, k, -1, w.crossing + 1);
        const std::uint32_t width =
            std::uint32_t(w.action > 0 ? w.crossing : bins_.count - w.crossing - 1);
        const std::uint64_t lanes =
            marks | lanes_where(w.codes.data() + b * BLOCK_HEATERS,
                                [=](std::uint32_t code) { return code - first < width; });
        const float to = w.action > 0 ? 1.0f : 0.0f;
        for (std::uint64_t left = lanes; left != 0; left &= left - 1)
            st.on[std::countr_zero(left)] = to;
    }

    // Episodes and stored heat of the fleet after the candidate's last minute.
    void finish(Working& w) {
        const std::size_t types = fleet_.types.size();
        std::vector<double> episodes(types, 0.0), cold(types, 0.0), theta(types, 0.0);
        for (std::size_t b = 0; b < blocks_.size(); ++b) {
            const std::size_t k = blocks_[b].type;
            const kernels::ThermalBlock& st = w.state[b];
            for (int i = 0; i < blocks_[b].block->households.active_heaters; ++i) {
                episodes[k] += double(st.episodes[i]);
                cold[k] += double(st.cold_episodes[i]);
                theta[k] += double(st.theta_c[i]);
            }
        }
        for (std::size_t k = 0; k < types; ++k) {
            const FleetType& type = fleet_.types[k];
            const double heaters = type.weight_mw / type.heater_mw;
            w.trace.episodes += heaters * episodes[k];
            w.trace.cold_episodes += heaters * cold[k];
            w.trace.heat_mwh += type.capacity_mwh_c * theta[k];
        }
        if (plan_.keep_states && w.trace.controlled && w.trace.failed_at < 0)
            w.trace.state = std::move(w.state);
    }

    const ControlledFleet& fleet_;
    const PassPlan& plan_;
    const kernels::Kernel& kernel_;
    bool stop_on_fail_;
    int start_ = 0;
    std::vector<BlockRef> blocks_;
    Bins bins_{0, 1};
    std::optional<WindowFlows> flows_;  // the minutes stepped under the controller
    std::vector<Working> work_;
    std::vector<std::int64_t> counts_;
    std::vector<std::uint64_t> keys_;          // switch_crossing's, reused
    std::vector<std::int32_t> bucket_counts_;  // [bucket * types + type]
    // scratch() runs once per block and minute: a native thread-local key per pass instead of
    // the default hash of the thread's id.
    tbb::enumerable_thread_specific<ThreadScratch, tbb::cache_aligned_allocator<ThreadScratch>,
                                    tbb::ets_key_per_instance>
        scratch_;
};

}  // namespace

std::vector<CandidateTrace> run_pass(const ControlledFleet& fleet, const PassPlan& plan,
                                     std::vector<CandidateTrace> candidates, bool stop_on_fail,
                                     const kernels::Kernel& kernel) {
    return Pass(fleet, plan, std::move(candidates), stop_on_fail, kernel).run();
}

}  // namespace ewhflex
