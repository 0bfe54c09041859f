// The [room] table: the room temperatures of Sec. II.C.
#pragma once

namespace ewhflex {

struct Range {
    double lo = 0.0;
    double hi = 0.0;
};

struct RoomTable {
    double cooled_share = 0.30;    // p_c, ISTAT 2013 (data/SOURCES.md)
    Range room_min_c{18.0, 20.0};  // T_e,min ~ U[18,20], Sec. II.C
    Range room_max_c{24.0, 26.0};  // T_e,max ~ U[24,26] (the paper's "[26,24]" is a typo)
};

}  // namespace ewhflex
