#include "simulation_cache.hpp"

#include <fmt/format.h>

#include "activation_table.hpp"
#include "scenario.hpp"
#include "scenario_params.hpp"
#include "water_constants.hpp"

namespace ewhflex {

std::optional<TypeTallies> SimulationCache::find(const std::string& key) const {
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(key);
    if (it == entries_.end()) return std::nullopt;
    ++hits_;
    return it->second;
}

int SimulationCache::hits() const {
    std::lock_guard lock(mutex_);
    return hits_;
}

void SimulationCache::insert(const std::string& key, TypeTallies entry) {
    std::lock_guard lock(mutex_);
    entries_.emplace(key, std::move(entry));
}

std::string parameters_key(const Scenario& s, const Inputs& in, bool simulation_only) {
    std::string key;
    for (const ScenarioParam& p : scenario_params()) {
        if (simulation_only && !p.simulation) continue;
        std::string value = param_value_json(p, s);
        if (std::holds_alternative<Field<std::filesystem::path>>(p.member))
            for (const auto& c : in.checksums)
                if (c.role == p.key) value = c.sha256;
        key += p.name() + "=" + value + " ";
    }
    return key + fmt::format("step_s={} Sw={} rho={}", s.water().step_s,
                             s.water().water_specific_heat, s.water().water_density);
}

std::string simulation_key(const Scenario& s, const Inputs& in) {
    return parameters_key(s, in, true) + (s.activation().present ? " events" : " no-events");
}

std::string type_key(const Scenario& s, const Inputs& in, const SubaggregateType& type) {
    return simulation_key(s, in) + " type=" + in.zones[type.zone] + "/" +
           in.classes[type.ewh_class].name;
}

}  // namespace ewhflex
