// A scenario held as its TOML table (what the file says, plus overrides) and the validated
// Scenario read from it. Overrides go through the sweep's override code, so
// set("room.cooled_share", 0.4) means what the same key means in a sweep or a TOML file.
#pragma once

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "scenario.hpp"

namespace ewhflex::python {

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
    Scenario resolved_;
    std::map<std::string, std::string> labels_;  // "table.key" -> the call that set it
};

void bind_scenario(pybind11::module_& m);

}  // namespace ewhflex::python
