// The temperatures within which heaters may be switched against their thermostat, apart from
// how they are formed (set_points.cpp) so that the tallies that count them need not know it.
#pragma once

namespace ewhflex {

// The limits the priority controller switches within (docs/model.md §20), in the kernels'
// theta = T - T_sp of the base set-point: the battery (§22) counts the heaters within them.
struct SwitchLimits {
    float theta_max;  // T_max - T_sp: switch on only below it
    float theta_lo;   // T_0^min - T_sp: switch off only above it, the comfort limit
};

}  // namespace ewhflex
