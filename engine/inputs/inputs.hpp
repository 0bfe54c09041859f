// The data tables a scenario points to, loaded and validated before any simulation.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "hourly_profile.hpp"
#include "products.hpp"

namespace ewhflex {

struct Scenario;

struct EwhClass {
    std::string name;   // e.g. "80l"
    std::string model;  // Table I
    int line = 0;       // in the classes table, for messages
    double capacity_l = 0.0;
    double power_w = 0.0;
    double shell_resistance_c_per_w = 0.0;  // R = (T_test - T_room) / (E * 1000 / 24)
    double diffusion_percent = 0.0;
};

struct Area {
    std::string name;
    double installed_mw = 0.0;
    std::vector<double> zone_percent;  // per Inputs::zones, as printed (Table II)
};

struct Inputs {
    std::vector<EwhClass> classes;
    std::vector<std::string> zones;                                  // from the areas table header
    std::vector<Area> areas;                                         // every row of the areas table
    std::map<std::string, std::array<HourlyProfile, 12>> ambient_c;  // zone -> month -> hour
    std::array<double, 12> cold_water_c{};                           // per month
    std::array<int, 12> cold_water_line{};    // line of each month in the cold-water table
    HourlyProfile hot_water_share_percent{};  // renormalised to sum exactly 100

    struct Checksum {
        std::string role;
        std::string path;
        std::string sha256;
    };
    std::vector<Checksum> checksums;
    std::vector<Product> products;  // the scenario's dispatch.products, read and checked

    const Area& area(const std::string& name) const;
};

// Reads every table the scenario names (its data files and dispatch products), each checked
// on its own.
Inputs read_inputs(const Scenario& scenario);

// The files read_inputs() reads for the scenario, as one string: scenarios with the same key
// read the same Inputs (a sweep reads them once for all its cases that share the key).
std::string inputs_key(const Scenario& scenario);

// Checks the scenario against its tables: the selected areas exist, their zones have ambient
// data, T* lies between cold water and T_max.
void check_inputs(const Scenario& scenario, const Inputs& in);

// read_inputs(), then check_inputs().
Inputs load_inputs(const Scenario& scenario);

}  // namespace ewhflex
