// The [demand] table: the hot-water draws of Sec. II.D.
#pragma once

namespace ewhflex {

struct DemandTable {
    double daily_volume_l = 142.0;    // mean daily mixed volume, Sec. III.F
    int draw_min_duration_min = 1;    // tau_short, Sec. II.D
    int draw_max_duration_min = 10;   // tau_long
    double draw_min_flow_lpm = 4.0;   // w_min
    double draw_max_flow_lpm = 12.0;  // w_max
};

}  // namespace ewhflex
