// The integer tallies of a run, indexed by (type, month index, condition kind) in one flat
// array, and the battery's counts of the base states (docs/model.md §22) by (type, month). Sums of
// counts are exact, so tallies from replicas, heater-block pieces or processes add element-wise in
// any order and give the same bits.
#pragma once

#include <cstdint>
#include <vector>

#include "battery_tally.hpp"
#include "condition_kinds.hpp"
#include "condition_tally.hpp"

namespace ewhflex {

struct RunTable;

class ConditionTallies {
  public:
    ConditionTallies() = default;
    ConditionTallies(std::size_t types, std::size_t months)
        : types_(types),
          months_(months),
          tallies_(types * months * OPERATING_CONDITIONS),
          battery_(types * months) {}

    ConditionTally& operator()(std::size_t type, std::size_t month, int kind) {
        return tallies_[index(type, month, kind)];
    }
    const ConditionTally& operator()(std::size_t type, std::size_t month, int kind) const {
        return tallies_[index(type, month, kind)];
    }
    BatteryTally& battery(std::size_t type, std::size_t month) {
        return battery_[type * months_ + month];
    }
    const BatteryTally& battery(std::size_t type, std::size_t month) const {
        return battery_[type * months_ + month];
    }
    std::size_t types() const { return types_; }
    std::size_t months() const { return months_; }

    // Element-wise sum of a table of the same shape.
    void add(const ConditionTallies& other);
    // Type `type` of this table becomes type `from` of `other` (same months).
    void set_type(std::size_t type, const ConditionTallies& other, std::size_t from = 0);
    // Every count in one fixed order, e.g. to pack the table into a message and back.
    template <typename Visit>
    void for_each_count(Visit visit) {
        for (ConditionTally& t : tallies_) {
            for (std::int64_t& on : t.on) visit(on);
            visit(t.episodes);
            visit(t.cold_episodes);
        }
        for (BatteryTally& b : battery_) b.for_each_count(visit);
    }

  private:
    std::size_t index(std::size_t type, std::size_t month, int kind) const {
        return (type * months_ + month) * OPERATING_CONDITIONS + std::size_t(kind);
    }
    std::size_t types_ = 0, months_ = 0;
    std::vector<ConditionTally> tallies_;
    std::vector<BatteryTally> battery_;
};

// Duty of one (type, month, kind): mean thermostat state over heaters and measured days.
double mean_duty(const ConditionTally& t, const RunTable& s);
// Share of withdrawal episodes that started at or below T*.
double cold_share(const ConditionTally& t);

}  // namespace ewhflex
