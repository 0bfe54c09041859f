// Every table of a scenario in one struct, for the code that walks all parameters (the reader,
// the descriptors, run.json); everything else includes only the tables it reads.
#pragma once

#include "activation_table.hpp"
#include "data_table.hpp"
#include "demand_table.hpp"
#include "dispatch_table.hpp"
#include "flexibility_table.hpp"
#include "room_table.hpp"
#include "run_table.hpp"
#include "thermal_table.hpp"
#include "water_constants.hpp"

namespace ewhflex {

// The tables, listed once: a descriptor's member pointer `&ScenarioTables::heaters` reaches a
// parameter through the table that holds it.
template <class... Table>
struct TablesOf : Table... {};
struct ScenarioTables : TablesOf<RunTable, ThermalTable, DemandTable, RoomTable, FlexibilityTable,
                                 ActivationTable, DispatchTable, DataTable, WaterConstants> {};

}  // namespace ewhflex
