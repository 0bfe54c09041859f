// Activation events (docs/model.md, "Activation events"): what one type's simulation steps
// beside its operating conditions (the integer tallies it returns: condition_tally.hpp). An event
// is a set-point schedule of its own: the base set-point until its start, the held set-point (the
// max-OC for up, the min-OC for down) over its window, the base again until the horizon ends.
#pragma once

#include <string>
#include <vector>

namespace ewhflex {

struct ActivationTable;

// The directions' names, signs and held kinds are DIRECTION_KINDS (condition_kinds.hpp).
enum class Direction { Up, Down };

// One event of a scenario without its area and month: directions x starts x windows, in this
// order (direction slowest).
struct EventSpec {
    Direction direction;
    int start_min;   // tau, minute of the measured day
    int window_min;  // Delta t
    int horizon_min;
    int length_min() const { return window_min + horizon_min; }
};
std::vector<EventSpec> scenario_events(const ActivationTable& s);

// One event of one month in a type's simulation: indices into SimulationSetup::conditions.
struct EventCondition {
    std::size_t base;  // the month's base-OC
    std::size_t held;  // the month's max-OC (up) or min-OC (down); the base if min is clamped
    int start_min;
    int window_min;
    int length_min;
};

struct ActivationSetup {
    std::vector<EventCondition> events;
    int ramp_min = 0;
    int release_min = 0;
};

}  // namespace ewhflex
