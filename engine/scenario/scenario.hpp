// Every parameter of the method, with the paper's values as defaults, read from a TOML
// scenario file. Data paths are resolved against the scenario file's own folder.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace ewhflex {

// The scenario's tables (their headers: <table>_table.hpp). A file includes the tables it
// reads, so that a new key of one table rebuilds only what uses that table.
struct RunTable;
struct ThermalTable;
struct DemandTable;
struct RoomTable;
struct FlexibilityTable;
struct ActivationTable;
struct DispatchTable;
struct DataTable;
struct WaterConstants;
struct ScenarioTables;  // all of them, for the code that walks every parameter

struct Scenario {
    Scenario();  // the paper's values (the tables' defaults)
    Scenario(const Scenario& other);
    Scenario& operator=(const Scenario& other);
    ~Scenario();

    // One accessor per TOML table: `s.run().heaters` is [run] heaters.
    const RunTable& run() const;
    RunTable& run();
    const ThermalTable& thermal() const;
    ThermalTable& thermal();
    const DemandTable& demand() const;
    DemandTable& demand();
    const RoomTable& room() const;
    RoomTable& room();
    const FlexibilityTable& flexibility() const;
    FlexibilityTable& flexibility();
    const ActivationTable& activation() const;
    ActivationTable& activation();
    const DispatchTable& dispatch() const;
    DispatchTable& dispatch();
    const DataTable& data() const;
    DataTable& data();
    const WaterConstants& water() const;  // the constants of eq. (1), not settable
    WaterConstants& water();
    const ScenarioTables& tables() const;
    ScenarioTables& tables();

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

  private:
    std::unique_ptr<ScenarioTables> tables_;
};

// The built-in scenario: scenarios/paper.toml of the data folder (data_location.hpp).
std::filesystem::path default_scenario_path();

// Reads and validates a scenario file; throws InputError naming the file, line and key.
Scenario load_scenario(const std::filesystem::path& file);

// Checks the cross-parameter rules (each value's own range and repeats are the reader's);
// messages name where the offending value came from (Scenario::sources).
void validate_scenario(const Scenario& s);

}  // namespace ewhflex
