// Overriding one scenario parameter by its "table.key" name, as sweeps ([set], [axes]) and the
// Python module's Scenario.set do: the value replaces the key in the scenario's TOML table,
// which is then read and validated like a file.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>

namespace ewhflex {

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

}  // namespace ewhflex
