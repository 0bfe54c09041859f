// Every parameter of the method, with the paper's values as defaults, read from a TOML
// scenario file. Data paths are resolved against the scenario file's own folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ewhflex {

struct Range {
    double lo = 0.0;
    double hi = 0.0;
};

struct Scenario {
    std::filesystem::path file;  // empty for the built-in defaults

    // [run]
    std::uint32_t seed = 20200101;
    long heaters = 100000;         // N, Sec. II.A
    long t0min_profiles = 500000;  // L, Sec. II.E
    int warmup_days = 2;
    int measured_days = 1;
    int replicas = 10;  // independent sub-samples of the N heaters, for confidence intervals
    std::vector<int> months{2, 5, 8, 11};
    std::vector<std::string> areas{"Sicily", "Italy"};

    // [thermal]
    double desired_temp_c = 40.0;   // T*, Sec. II.A g)
    double base_setpoint_c = 65.0;  // base-OC, Sec. II.B
    double max_temp_c = 75.0;       // T_max, Table I
    double deadband_c = 5.0;        // 2 Delta, Table I

    // [demand]
    double daily_volume_l = 142.0;    // mean daily mixed volume, Sec. III.F
    int draw_min_duration_min = 1;    // tau_short, Sec. II.D
    int draw_max_duration_min = 10;   // tau_long
    double draw_min_flow_lpm = 4.0;   // w_min
    double draw_max_flow_lpm = 12.0;  // w_max

    // [room]
    double cooled_share = 0.30;    // p_c, ISTAT 2013 (data/SOURCES.md)
    Range room_min_c{18.0, 20.0};  // T_e,min ~ U[18,20], Sec. II.C
    Range room_max_c{24.0, 26.0};  // T_e,max ~ U[24,26] (the paper's "[26,24]" is a typo)

    // [flexibility]
    std::vector<int> windows_min{15, 30, 45, 60};
    int start_step_min = 15;

    // [activation] (docs/model.md section 19): the events are the product directions x
    // starts x windows, each run beside the base until start + window + horizon.
    bool activation = false;  // the scenario has an [activation] table
    std::vector<std::string> activation_directions{"up", "down"};
    std::vector<int> activation_start_min{1020};  // minutes of the day (default 17:00)
    int activation_start_step_min = 0;            // > 0: every k minutes instead of the list
    std::vector<int> activation_windows_min{60};
    int activation_horizon_min = 720;  // H
    int activation_ramp_min = 0;       // heater i switches at start + U{0..ramp-1}
    int activation_release_min = 0;    // and returns at start + window + U{0..release-1}
    // The event start minutes, ascending.
    std::vector<int> activation_starts() const;

    // [dispatch] (docs/model.md §20-§21): bids held by the priority controller, directions x
    // starts x windows, each followed by a horizon of free (or capped) release; and the
    // products (data/products/*.toml, or files) whose qualification the run reports.
    bool dispatch = false;  // the scenario has a [dispatch] table
    std::vector<std::string> dispatch_directions{"up", "down"};
    std::vector<int> dispatch_start_min{1080};  // minutes of the day (default 18:00)
    int dispatch_start_step_min = 0;            // > 0: every k minutes instead of the list
    std::vector<int> dispatch_windows_min{60};
    int dispatch_horizon_min = 720;      // H
    double dispatch_rebound_cap = -1.0;  // c, a share of the bid; -1: free release
    std::vector<std::string> dispatch_products;
    // The dispatch start minutes, ascending.
    std::vector<int> dispatch_starts() const;

    // [data]
    std::filesystem::path classes_csv;
    std::filesystem::path areas_csv;
    std::filesystem::path ambient_csv;
    std::filesystem::path cold_water_csv;
    std::filesystem::path hot_water_share_csv;

    // Physical constants of eq. (1), docs/model.md §1.
    double step_s = 60.0;
    double water_specific_heat = 4186.0;  // S_w, J/(kg degC)
    double water_density = 1.0;           // rho, kg/l

    double half_band_c() const { return deadband_c / 2.0; }

    // Where a parameter's value came from, for messages: the scenario file and line, or the
    // command-line option that overrode it. Keys are "table.key".
    struct Source {
        std::string where;
        int line = 0;
    };
    std::map<std::string, Source> sources;
    Source source_of(const std::string& key) const {
        const auto it = sources.find(key);
        return it != sources.end() ? it->second : Source{file.string(), 0};
    }
};

// The built-in scenario: scenarios/paper.toml of the data folder (data_location.hpp).
std::filesystem::path default_scenario_path();

// Reads and validates a scenario file; throws InputError naming the file, line and key.
Scenario load_scenario(const std::filesystem::path& file);

// Checks the cross-parameter rules (each value's own range and repeats are the reader's);
// messages name where the offending value came from (Scenario::sources).
void validate_scenario(const Scenario& s);

}  // namespace ewhflex
