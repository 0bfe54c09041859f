// Overriding scenario parameters by their "table.key" names: the one path of every door that
// sets a parameter outside the scenario file (the command line's --heaters, --seed, --areas
// and --months, Python's keyword arguments and Scenario.set, a sweep's [set] and axes). Each
// value replaces the key in the scenario's TOML table, which is then read and validated like a
// file, so that the same bad value gets the same check and message whichever door it came
// through; only the place the message names differs (the option, the argument, the sweep line).
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scenario.hpp"

namespace ewhflex {

struct ScenarioParam;

// A value given for one parameter from outside the scenario file.
struct ScenarioOverride {
    std::string table, key;
    std::shared_ptr<const toml::node> value;
    Scenario::Source at;  // where it was given; messages about the key name it
};

// Splits "table.key" after checking that it names a scenario parameter; otherwise throws
// InputError at `at` in `file` with a "did you mean".
std::pair<std::string, std::string> split_override_key(const std::string& dotted,
                                                       const toml::node& at,
                                                       const std::string& file);

// A copy of `value`; a [data] path is made absolute against `dir` (the folder of the file or
// program that wrote it), so that the base scenario's folder does not change its meaning.
std::unique_ptr<toml::node> resolve_override(const std::string& table, const toml::node& value,
                                             const std::filesystem::path& dir);

// root[table][key] = value, creating the table if needed.
void assign_override(toml::table& root, const std::string& table, const std::string& key,
                     const toml::node& value);

// A command-line option's text as the TOML value of parameter `p`: a list parameter's text
// split at commas (empty items dropped), each item a string for a list of strings, else a
// whole number or a number when it reads as one and a string otherwise, for the reader to
// refuse with its message. Throws InputError(option) for a whole number beyond 64 bits.
std::shared_ptr<const toml::node> override_from_text(const ScenarioParam& p,
                                                     const std::string& text,
                                                     const std::string& option);

// The message for a whole number beyond TOML's 64 bits, `shown` as the door writes it.
std::string beyond_64_bits(const std::string& shown);

// The scenario `file`, whose table is `root`, with `overrides` assigned in order (a later one
// of the same key wins), read and validated as a file is. An error about an overridden key
// names its override's place, and so do checks made later (Scenario::sources).
Scenario scenario_with_overrides(toml::table root, const std::filesystem::path& file,
                                 const std::vector<ScenarioOverride>& overrides);

}  // namespace ewhflex
