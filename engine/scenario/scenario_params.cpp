#include "scenario_params.hpp"

#include <nlohmann/json.hpp>

#include "scenario.hpp"
#include "scenario_tables.hpp"

namespace ewhflex {

const char* ScenarioParam::type() const {
    return std::visit(Overloaded{
                          [](Field<std::uint32_t>) { return "integer"; },
                          [](Field<long>) { return "integer"; },
                          [](Field<int>) { return "integer"; },
                          [](Field<double>) { return "number"; },
                          [](Field<Range>) { return "pair of numbers"; },
                          [](RealPair) { return "pair of numbers"; },
                          [](IntPair) { return "pair of integers"; },
                          [](Field<std::vector<int>>) { return "list of integers"; },
                          [](Field<std::vector<std::string>>) { return "list of strings"; },
                          [](Field<std::filesystem::path>) { return "file"; },
                      },
                      member);
}

bool ScenarioParam::has_range() const {
    return !std::holds_alternative<Field<std::vector<std::string>>>(member) &&
           !std::holds_alternative<Field<std::filesystem::path>>(member);
}

int ScenarioParam::member_count() const {
    return std::holds_alternative<IntPair>(member) || std::holds_alternative<RealPair>(member) ? 2
                                                                                               : 1;
}

const std::vector<ScenarioParam>& scenario_params() {
    using S = ScenarioTables;
    static const std::vector<ScenarioParam> params{
        // table, key, member, lo, hi, unit, label, changes the simulation
        {"run", "seed", &S::seed, 0, 4294967295.0, "–", "random seed", true},
        {"run", "heaters", &S::heaters, 1, 1e8, "–", "N, simulated heaters", true},
        {"run", "t0min_profiles", &S::t0min_profiles, 100, 1e7, "–", "L, $T_0^{min}$ profiles",
         true},
        {"run", "warmup_days", &S::warmup_days, 0, 60, "d", "warm-up days", true},
        {"run", "measured_days", &S::measured_days, 1, 60, "d", "measured days", true},
        {"run", "replicas", &S::replicas, 1, 1000, "–", "replicas (confidence intervals)", true},
        {"run", "months", &S::months, 1, 12, "", "months", true},
        {"run", "areas", &S::areas, 0, 0, "", "areas", false},

        {"thermal", "desired_temp_c", &S::desired_temp_c, 1, 99, "°C", "T*, desired temperature",
         true},
        {"thermal", "base_setpoint_c", &S::base_setpoint_c, 1, 99, "°C", "base set-point", true},
        {"thermal", "max_temp_c", &S::max_temp_c, 1, 99, "°C",
         "$T_{max}$, maximum water temperature", true},
        {"thermal", "deadband_c", &S::deadband_c, 0.1, 20, "°C", "2Δ, dead band", true},

        {"demand", "daily_volume_l", &S::daily_volume_l, 0, 2000, "l",
         "$\\bar{w}_d$, daily hot-water volume", true},
        {"demand", "draw_duration_min",
         IntPair{&S::draw_min_duration_min, &S::draw_max_duration_min}, 1, 120, "min",
         "draw duration", true},
        {"demand", "draw_flow_lpm", RealPair{&S::draw_min_flow_lpm, &S::draw_max_flow_lpm}, 0.01,
         100, "l/min", "draw flow", true},

        {"room", "cooled_share", &S::cooled_share, 0, 1, "–",
         "$p_c$, share of air-cooled households", true},
        {"room", "min_temp_c", &S::room_min_c, -30, 60, "°C", "minimum room temperature", true},
        {"room", "max_temp_c", &S::room_max_c, -30, 60, "°C", "maximum room temperature", true},

        {"flexibility", "windows_min", &S::windows_min, 1, 180, "min", "Δt, flexibility windows",
         false},
        {"flexibility", "start_step_min", &S::start_step_min, 1, 1440, "min", "start step", false},

        // Events are stepped in the types' simulations and cached with them (docs/model.md
        // §17, §19), so they are part of the simulation key.
        {"activation", "directions", &S::activation_directions, 0, 0, "", "event directions", true},
        {"activation", "start_min", &S::activation_start_min, 0, 1439, "min", "τ, event starts",
         true},
        {"activation", "start_step_min", &S::activation_start_step_min, 0, 1440, "min",
         "event start step (0: the start_min list)", true},
        {"activation", "windows_min", &S::activation_windows_min, 1, 1440, "min",
         "Δt, event windows", true},
        {"activation", "horizon_min", &S::activation_horizon_min, 1, 1440, "min",
         "H, event horizon", true},
        {"activation", "ramp_min", &S::activation_ramp_min, 0, 1440, "min", "staggered switch-on",
         true},
        {"activation", "release_min", &S::activation_release_min, 0, 1440, "min",
         "staggered release", true},

        // Dispatches run after the types' simulations, from their base states (docs/model.md
        // §20): they do not change the tallies the simulation cache keeps.
        {"dispatch", "directions", &S::dispatch_directions, 0, 0, "", "dispatch directions", false},
        {"dispatch", "start_min", &S::dispatch_start_min, 0, 1439, "min", "τ, dispatch starts",
         false},
        {"dispatch", "start_step_min", &S::dispatch_start_step_min, 0, 1440, "min",
         "dispatch start step (0: the start_min list)", false},
        {"dispatch", "windows_min", &S::dispatch_windows_min, 1, 1440, "min", "D, dispatch windows",
         false},
        {"dispatch", "horizon_min", &S::dispatch_horizon_min, 0, 1440, "min", "H, dispatch horizon",
         false},
        {"dispatch", "rebound_cap", &S::dispatch_rebound_cap, -1, 10, "–",
         "c, rebound cap (share of the bid; -1: free release)", false},
        {"dispatch", "products", &S::dispatch_products, 0, 0, "", "products checked", false},

        // Files change the simulation through their content (keyed by SHA-256); the areas
        // table only weights the sub-aggregate types.
        {"data", "classes", &S::classes_csv, 0, 0, "", "EWH classes table (file)", true},
        {"data", "areas", &S::areas_csv, 0, 0, "", "areas table (file)", false},
        {"data", "ambient", &S::ambient_csv, 0, 0, "", "ambient temperature table (file)", true},
        {"data", "cold_water", &S::cold_water_csv, 0, 0, "", "cold-water temperature table (file)",
         true},
        {"data", "hot_water_share", &S::hot_water_share_csv, 0, 0, "",
         "hourly hot-water profile (file)", true},
    };
    return params;
}

const ScenarioParam* find_scenario_param(const std::string& dotted) {
    for (const ScenarioParam& p : scenario_params())
        if (p.name() == dotted) return &p;
    return nullptr;
}

std::string param_value_json(const ScenarioParam& p, const Scenario& s) {
    const nlohmann::json value =
        std::visit(Overloaded{
                       [&](Field<Range> m) {
                           return nlohmann::json{(s.tables().*m).lo, (s.tables().*m).hi};
                       },
                       [&](IntPair m) {
                           return nlohmann::json{s.tables().*m.lo, s.tables().*m.hi};
                       },
                       [&](RealPair m) {
                           return nlohmann::json{s.tables().*m.lo, s.tables().*m.hi};
                       },
                       [&](Field<std::filesystem::path> m) {
                           return nlohmann::json((s.tables().*m).string());
                       },
                       [&](auto m) { return nlohmann::json(s.tables().*m); },
                   },
                   p.member);
    return value.dump();
}

bool scenario_holds(const ScenarioParam& p, const Scenario& s) {
    // The optional tables of windowed schedules, each with its starts as a list or a step.
    const std::string_view table = p.table;
    int step = 0;
    if (table == "activation") {
        if (!s.activation().present) return false;
        step = s.activation().activation_start_step_min;
    } else if (table == "dispatch") {
        if (!s.dispatch().present) return false;
        step = s.dispatch().dispatch_start_step_min;
    } else {
        return true;
    }
    return p.key != std::string_view(step > 0 ? "start_min" : "start_step_min");
}

}  // namespace ewhflex
