// The kinds of condition a sub-aggregate type is simulated under (docs/model.md §8 and §19),
// written once. Every condition is a set-point schedule per heater:
// - a constant kind holds one of the month's set-points all day: base-OC, max-OC and min-OC,
//   in the order of the tables' columns (the index is `OperatingCondition`; which set-point
//   each holds is `kind_setpoint_c` of set_points.hpp, apart so that the scenario's reader,
//   which checks the names, need not know the set-points);
// - an event direction is a windowed schedule: the base set-point until the event's start
//   (or the heater's staggered switch minute), the set-point of its `held` kind during the
//   window, the base again after it; its steady counterpart is the margin upper - lower.
// The condition list (condition_list.cpp), the tallies, the area profiles, the flexibility
// margins and the events' potential all iterate these two tables.
#pragma once

#include <array>
#include <string_view>

#include "activation.hpp"

namespace ewhflex {

struct ConditionKind {
    std::string_view name;  // "base", "max", "min": the tables' names
};

enum OperatingCondition { BASE = 0, MAX = 1, MIN = 2 };

inline constexpr std::array<ConditionKind, 3> CONDITION_KINDS{{{"base"}, {"max"}, {"min"}}};
inline constexpr int OPERATING_CONDITIONS = int(CONDITION_KINDS.size());

struct DirectionKind {
    Direction direction;
    std::string_view name;  // "up", "down": the scenario's and the tables' names
    int sign;               // s of docs/model.md §19: the signed deviation is s (event - base)
    int held;               // the constant kind an event holds over its window
    int upper, lower;       // ΔP = P^upper - P^lower (eq. (4))
};

// In the order of `Direction`, so that a direction indexes this table.
inline constexpr std::array<DirectionKind, 2> DIRECTION_KINDS{{
    {Direction::Up, "up", +1, MAX, MAX, BASE},
    {Direction::Down, "down", -1, MIN, BASE, MIN},
}};

inline const DirectionKind& direction_kind(Direction d) {
    return DIRECTION_KINDS[std::size_t(d)];
}
// The direction of a scenario's name, or nullptr for a name that is none.
inline const DirectionKind* find_direction(std::string_view name) {
    for (const DirectionKind& d : DIRECTION_KINDS)
        if (d.name == name) return &d;
    return nullptr;
}

}  // namespace ewhflex
