// One sub-aggregate type's heaters for the dispatches of one month and measured day
// (docs/model.md §20): the base condition stepped block by block up to the measured day, its
// states kept at a cursor minute that moves forward through the day's dispatch starts, and the
// mixed flows of the measured day and the next kept sparse (a heater draws in about 18 of the
// 1440 minutes of a day), so that the dispatches can step the whole area minute by minute
// without holding every heater's dense flow rows.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "block_inputs.hpp"
#include "draw_model.hpp"
#include "heater_block.hpp"
#include "kernel_table.hpp"

namespace ewhflex {

struct Scenario;

// Minutes of a dispatch day: the measured day (0 .. 1439) and the next (1440 .. 2879).
inline constexpr int DISPATCH_DAY_MINUTES = 2 * kernels::MINUTES_PER_DAY;

// One heater's mixed flow in one minute of the dispatch day.
struct SparseFlow {
    std::uint16_t minute;
    std::uint8_t lane;
    float lpm;
};

struct FleetBlock {
    kernels::HouseholdBlock households{};
    kernels::ThermalBlock state{};  // the base condition at the fleet's cursor minute
    std::vector<SparseFlow> flows;  // ascending minute, then lane
    std::size_t cursor_flow = 0;    // the first of `flows` at or after the cursor minute
    long first_heater = 0;
    int replica = 0;  // block index modulo the replicas (simulation.hpp)

    // The flows of minutes [from, to) into dense rows `rows[(m - offset) * 64 + lane]` that
    // are zero there; returns the position after the last flow used.
    std::size_t scatter(int from, int to, int offset, float* rows) const;
    // The first position whose minute is at least m.
    std::size_t first_at(int m) const;
    // Steps `conds` through minutes [from, to) of the dispatch day on dense rows (one per
    // dispatch-day minute), their on counts (if any) indexed by dispatch-day minute: a kernel
    // call per day, for all the conditions at once (neither changes bits).
    void step(const kernels::Kernel& kernel, const float* rows, int from, int to,
              std::span<const kernels::BlockCondition> conds) const;
};

class TypeFleet {
  public:
    // Steps the base condition of every block through the warm-up and the measured days
    // before `measured_day`, keeping its states at that day's midnight and its flows.
    TypeFleet(const Scenario& s, const DrawModel& draws, std::uint32_t type_id,
              const kernels::StepParams& base, int measured_day, const kernels::Kernel& kernel,
              const std::atomic<bool>* cancel);

    // Moves the cursor forward to `minute` of the measured day (base states stepped on).
    void advance_to(int minute, const kernels::Kernel& kernel);
    int cursor() const { return cursor_; }

    // Heaters on in each minute [cursor, cursor + length) of a condition stepped from the
    // cursor's states, per replica: `from` before the cursor (every heater switching at the
    // cursor, docs/model.md §19) then `held` until cursor + held_min, then the base. With
    // from == held == the base this is the base's continuation. The states do not move.
    std::vector<std::vector<std::int64_t>> on_counts(const kernels::StepParams& held, int held_min,
                                                     int length, int replicas,
                                                     const kernels::Kernel& kernel) const;

    const kernels::StepParams& base() const { return base_; }
    const std::vector<FleetBlock>& blocks() const { return blocks_; }

  private:
    const kernels::StepParams& base_;
    std::vector<FleetBlock> blocks_;
    int cursor_ = 0;
};

}  // namespace ewhflex
