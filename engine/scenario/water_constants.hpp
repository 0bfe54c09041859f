// The physical constants of eq. (1) (docs/model.md §1): not a table of the scenario file, but
// part of what determines a simulation.
#pragma once

namespace ewhflex {

struct WaterConstants {
    double step_s = 60.0;
    double water_specific_heat = 4186.0;  // S_w, J/(kg degC)
    double water_density = 1.0;           // rho, kg/l
};

}  // namespace ewhflex
