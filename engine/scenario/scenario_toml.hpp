// The TOML side of scenarios, for the code that builds scenarios from tables (sweeps).
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scenario.hpp"

namespace ewhflex {

// Parses a TOML file; syntax errors become InputError with line and column.
toml::table parse_toml_file(const std::filesystem::path& file);
// The same for the text of `file` already read: every call gives a table with its source
// positions (toml++ does not copy them with a table, so a copy loses its lines and columns).
toml::table parse_toml_text(const std::string& text, const std::filesystem::path& file);

// Where the keys given from outside the file were given ("table.key" -> the option, argument
// or sweep line): messages about them name that place (scenario_override.hpp).
using GivenKeys = std::map<std::string, Scenario::Source>;

// Reads and validates a scenario held in `root`; data paths are resolved against the folder
// of `file`, which also names the scenario in messages (but for the `given` keys).
Scenario scenario_from_table(const toml::table& root, const std::filesystem::path& file,
                             const GivenKeys& given = {});

// The same without the cross-parameter rules of validate_scenario: every key read and
// checked against its own range only.
Scenario read_scenario_table(const toml::table& root, const std::filesystem::path& file,
                             const GivenKeys& given = {});

// The table of the scenario file `file`, refused with what is wrong when it is no readable
// file (missing, a folder, ...) or not TOML.
toml::table parse_scenario_file(const std::filesystem::path& file);

// Every table of a scenario and its keys.
const std::map<std::string, std::vector<std::string>>& scenario_schema();

}  // namespace ewhflex
