// Simulations already run (docs/model.md §17), keyed by everything that determines them
// (not the areas and not the flexibility windows): the cases of a sweep that differ only in
// what is aggregated reuse them, events included. Safe to share between threads.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "inputs.hpp"
#include "subaggregate_types.hpp"
#include "type_simulation.hpp"

namespace ewhflex {

struct Scenario;

class SimulationCache {
  public:
    std::optional<TypeTallies> find(const std::string& key) const;
    void insert(const std::string& key, TypeTallies entry);
    int hits() const;  // successful finds so far

  private:
    mutable std::mutex mutex_;
    mutable int hits_ = 0;
    std::map<std::string, TypeTallies> entries_;
};

// "table.key=value" of every parameter (only those that change the simulation when
// `simulation_only`), files by the SHA-256 of their content, and the constants of eq. (1).
std::string parameters_key(const Scenario& s, const Inputs& in, bool simulation_only);
// What determines the simulation of every sub-aggregate type in a scenario: the parameters
// marked as changing the simulation (the [activation] keys among them) and whether the
// scenario has events at all.
std::string simulation_key(const Scenario& s, const Inputs& in);
// The key of one type's simulation.
std::string type_key(const Scenario& s, const Inputs& in, const SubaggregateType& type);

}  // namespace ewhflex
