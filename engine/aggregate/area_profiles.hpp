// Aggregation of docs/model.md §9, eq. (3)-(4): the power profile of each (area, month,
// condition kind), from the types' integer tallies and their nominal powers.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "condition_tallies.hpp"

namespace ewhflex {

class AreaProfiles {
  public:
    // One product per (month, kind): nominal powers (areas x types) times duty profiles
    // (types x minutes); `samples` = heaters x measured days.
    AreaProfiles(const Eigen::MatrixXd& nominal_mw, const ConditionTallies& tallies,
                 double samples);
    // MW in each minute of the day.
    std::span<const double> operator()(std::size_t area, std::size_t month, int kind) const {
        return {profiles_.data() + index(area, month, kind) * kernels::MINUTES_PER_DAY,
                std::size_t(kernels::MINUTES_PER_DAY)};
    }
    std::size_t areas() const { return areas_; }
    std::size_t months() const { return months_; }

  private:
    std::size_t index(std::size_t area, std::size_t month, int kind) const {
        return (area * months_ + month) * OPERATING_CONDITIONS + std::size_t(kind);
    }
    std::size_t areas_, months_;
    std::vector<double> profiles_;  // (area, month, kind)-major, 1440 minutes each
};

// The steady margin of a direction (eq. (4)): P^upper - P^lower in each minute.
std::vector<double> margin_mw(const AreaProfiles& p, std::size_t area, std::size_t month,
                              const DirectionKind& direction);

// The potential Delta P of docs/model.md §10 for a window [start, start + window) of any
// length up to a day, minutes taken modulo 1440: max(0, the smallest steady margin in it).
double window_potential_mw(const AreaProfiles& p, std::size_t area, std::size_t month,
                           const DirectionKind& direction, int start, int window);

}  // namespace ewhflex
