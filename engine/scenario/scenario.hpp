// Every parameter of the method, with the paper's values as defaults, read from a TOML
// scenario file. Data paths are resolved against the scenario file's own folder.
#pragma once

#include <filesystem>
#include <map>
#include <string>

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

// The scenario's tables, listed once: `Scenario` derives from each, so that a function that
// needs one table can take it alone while `s.max_temp_c` reads as before.
template <class... Table>
struct TablesOf : Table... {};
using ScenarioTables = TablesOf<RunTable, ThermalTable, DemandTable, RoomTable, FlexibilityTable,
                                ActivationTable, DispatchTable, DataTable, WaterConstants>;

struct Scenario : ScenarioTables {
    std::filesystem::path file;  // empty for the built-in defaults

    // Where a parameter's value came from, for messages: the scenario file and line, or the
    // command-line option that overrode it. Keys are "table.key".
    struct Source {
        std::string where;
        int line = 0;
    };
    std::map<std::string, Source> sources;
    Source source_of(const std::string& key) const {
        const auto it = sources.find(key);
        return it != sources.end() ? it->second : Source{file.string(), 0};
    }
};

// The built-in scenario: scenarios/paper.toml of the data folder (data_location.hpp).
std::filesystem::path default_scenario_path();

// Reads and validates a scenario file; throws InputError naming the file, line and key.
Scenario load_scenario(const std::filesystem::path& file);

// Checks the cross-parameter rules (each value's own range and repeats are the reader's);
// messages name where the offending value came from (Scenario::sources).
void validate_scenario(const Scenario& s);

}  // namespace ewhflex
