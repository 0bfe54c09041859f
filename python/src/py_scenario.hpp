// A scenario held as its file's TOML table and the overrides set on it, and the validated
// Scenario read from them. Overrides go through scenario_with_overrides, as the command
// line's and a sweep's do, so set("room.cooled_share", 0.4) means what the same key means in
// a sweep or a TOML file, with the same checks and messages.
#pragma once

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "scenario.hpp"
#include "scenario_override.hpp"

namespace ewhflex::python {

// "table.key" = a Python value (bool, int, float, str, path or a list of them) given at
// `label`; data paths are relative to the current folder.
ScenarioOverride python_override(const std::string& dotted, const pybind11::handle& value,
                                 const std::string& label);

class PyScenario {
  public:
    static PyScenario load(const std::filesystem::path& file);

    // Overrides "table.key" with a Python value (bool, int, float, str, path or a list of
    // them). Data paths are relative to the current folder. Errors that cannot point into the
    // file name `label` instead (default: set("table.key")).
    void set(const std::string& dotted, const pybind11::handle& value, const std::string& label);

    const Scenario& resolved() const { return resolved_; }
    // (table, key, value as JSON, whether it is a file path) of every parameter, in the order
    // of the parameter descriptors.
    std::vector<std::tuple<std::string, std::string, std::string, bool>> parameters() const;

  private:
    std::filesystem::path file_;
    toml::table root_;
    std::vector<ScenarioOverride> overrides_;  // one per key, each at the call that set it
    Scenario resolved_;
};

void bind_scenario(pybind11::module_& m);

}  // namespace ewhflex::python
