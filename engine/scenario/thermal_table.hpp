// The [thermal] table: the set-point temperatures and the thermostat band.
#pragma once

namespace ewhflex {

struct ThermalTable {
    double desired_temp_c = 40.0;   // T*, Sec. II.A g)
    double base_setpoint_c = 65.0;  // base-OC, Sec. II.B
    double max_temp_c = 75.0;       // T_max, Table I
    double deadband_c = 5.0;        // 2 Delta, Table I

    double half_band_c() const { return deadband_c / 2.0; }
};

}  // namespace ewhflex
