// A run's batteries as a year of hours in the form of PNNL's VBAT (the virtual battery of
// Hao et al. 2015, as OMF's vbatDispatch reads it): `ewhflex battery DIR --year YEAR`
// (docs/battery.md).
#pragma once

#include <string>
#include <vector>

#include "battery_readback.hpp"

namespace ewhflex {

inline constexpr int VBAT_HOURS = 8760;

// The VBAT table of `batteries` for `year`: header
//   area,hour_of_year,timestamp,upper_power,lower_power,upper_energy,lower_energy,
//   base_power,alpha_per_h
// and 8760 rows per area (areas in their order in `batteries`), hour_of_year 1..8760 and
// timestamp YYYY-MM-DDTHH:00 the hour's start on the run's clock. Each day takes its month's
// battery, hour by hour: upper_power = u_up, lower_power = u_down (MW), upper_energy = e_up,
// lower_energy = e_down (MWh), all magnitudes, never negative; base_power = p_base (MW) and
// alpha_per_h the month's leakage (1/h). In a leap year 29 February is left out, so that every
// other date keeps its hours. Throws InputError naming `source` when an area lacks months,
// naming them.
std::string vbat_year_csv(const std::vector<AreaMonthBattery>& batteries, int year,
                          const std::string& source);

// Whether `year` of the Gregorian calendar has a 29 February.
bool leap_year(int year);

}  // namespace ewhflex
