// One descriptor per scenario parameter: its TOML table and key, the Scenario member(s) that
// hold it, its allowed range, unit, label and whether it changes the simulation. The reader,
// the range validation, run.json, the simulation cache key, the sweep axes and the plot
// labels are all driven by scenario_params(); adding a key is one entry there (and its
// member in Scenario).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "scenario.hpp"

namespace ewhflex {

struct Range;  // room_table.hpp

// A parameter's member, reached through the table that holds it (scenario_tables.hpp).
template <class T>
using Field = T ScenarioTables::*;

// A pair [low, high] stored in two members.
struct IntPair {
    Field<int> lo, hi;
};
struct RealPair {
    Field<double> lo, hi;
};

// The member(s) of the tables a parameter is stored in; the alternative is its TOML type.
using ParamMember = std::variant<Field<std::uint32_t>, Field<long>, Field<int>, Field<double>,
                                 Field<Range>, IntPair, RealPair, Field<std::vector<int>>,
                                 Field<std::vector<std::string>>, Field<std::filesystem::path>>;

// Visits a ParamMember with one lambda per alternative (or a generic one for the rest).
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

struct ScenarioParam {
    const char* table;
    const char* key;
    ParamMember member;
    // Allowed values of the number, or of each element of a pair or list (inclusive). Not
    // used by string lists and file paths.
    double lo, hi;
    const char* unit;   // "–" for counts and shares, "" for names and files
    const char* label;  // for plots and messages: symbol of docs/model.md, then a description
    // Whether the value changes the simulated tallies of a sub-aggregate type (and so belongs
    // in simulation_key). Areas and flexibility windows only select and aggregate.
    bool simulation;

    std::string name() const { return std::string(table) + "." + key; }
    // "integer", "number", "pair of integers", "pair of numbers", "list of integers",
    // "list of strings" or "file".
    const char* type() const;
    // Whether lo/hi constrain the parameter (false for string lists and paths).
    bool has_range() const;
    // How many members of the tables the parameter occupies (two for the pairs).
    int member_count() const;
};

// Every scenario parameter, in the order of the paper's scenario file.
const std::vector<ScenarioParam>& scenario_params();
// The descriptor of "table.key", or nullptr.
const ScenarioParam* find_scenario_param(const std::string& dotted);

// The value of a parameter, as a JSON text (numbers, pairs and lists as JSON arrays).
std::string param_value_json(const ScenarioParam& p, const Scenario& s);

// Whether `s` holds parameter `p`: every parameter but those of [activation] when the
// scenario has no such table, and of its starts the list or the step, whichever it gives.
// The parameters a scenario holds, written as TOML, read back as the same scenario
// (run.json, Python's to_toml()).
bool scenario_holds(const ScenarioParam& p, const Scenario& s);

}  // namespace ewhflex
