#include "inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string_view>

#include "csv_table.hpp"
#include "data_table.hpp"
#include "demand_table.hpp"
#include "dispatch_table.hpp"
#include "draw_model.hpp"
#include "input_error.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "sha256.hpp"
#include "suggest.hpp"
#include "thermal_table.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

// Shares of a profile that should sum to 100 % may be off by rounding of the printed values;
// beyond this they are a mistake in the file.
constexpr double SHARE_SUM_TOLERANCE_PERCENT = 0.5;

std::vector<EwhClass> load_classes(const CsvTable& t) {
    static constexpr std::array<std::string_view, 8> header{"class",
                                                            "model",
                                                            "capacity_l",
                                                            "power_kw",
                                                            "standing_loss_kwh_per_day",
                                                            "loss_test_water_c",
                                                            "loss_test_ambient_c",
                                                            "diffusion_percent"};
    t.expect_header(header);
    std::vector<EwhClass> classes;
    std::set<std::string> seen;
    double diffusion_sum = 0.0;
    for (const CsvRow& row : t.rows()) {
        EwhClass c;
        c.name = t.text(row, 0);
        if (!seen.insert(c.name).second)
            t.fail(row, 0, "class " + quote_value(c.name) + " appears twice");
        c.model = row.cells[1];
        c.line = row.line;
        c.capacity_l = t.number_in(row, 2, 1.0, 10000.0);
        c.power_w = t.number_in(row, 3, 0.01, 100.0) * 1000.0;
        const double loss_kwh_day = t.number_in(row, 4, 1e-3, 100.0);
        const double water_c = t.number_in(row, 5, 0.0, 100.0);
        const double room_c = t.number_in(row, 6, -30.0, 60.0);
        if (water_c <= room_c)
            t.fail(row, 5,
                   "standing-loss test water temperature must be above the test room "
                   "temperature");
        // docs/model.md §1: R from the standing loss measured at 65 degC in a 20 degC room.
        c.shell_resistance_c_per_w = (water_c - room_c) / (loss_kwh_day * 1000.0 / 24.0);
        c.diffusion_percent = t.number_in(row, 7, 0.0, 100.0);
        diffusion_sum += c.diffusion_percent;
        classes.push_back(c);
    }
    if (std::abs(diffusion_sum - 100.0) > SHARE_SUM_TOLERANCE_PERCENT)
        t.fail_file(fmt::format("diffusion_percent sums to {}, expected 100 (within {})",
                                diffusion_sum, SHARE_SUM_TOLERANCE_PERCENT));
    return classes;
}

void load_areas(const CsvTable& t, Inputs& in) {
    static constexpr std::array<std::string_view, 2> prefix{"area", "installed_mw"};
    in.zones = t.header_after(prefix);
    std::set<std::string> zone_set;
    for (const auto& z : in.zones)
        if (z.empty() || !zone_set.insert(z).second)
            t.fail_header("zone column " + quote_value(z) +
                          " is empty or appears twice in the header");
    std::set<std::string> seen;
    for (const CsvRow& row : t.rows()) {
        Area a;
        a.name = t.text(row, 0);
        if (!seen.insert(a.name).second)
            t.fail(row, 0, "area " + quote_value(a.name) + " appears twice");
        a.installed_mw = t.number_in(row, 1, 0.0, 1e7);
        double sum = 0.0;
        for (std::size_t z = 0; z < in.zones.size(); ++z) {
            a.zone_percent.push_back(t.number_in(row, 2 + z, 0.0, 100.0));
            sum += a.zone_percent.back();
        }
        if (sum > 100.0 + SHARE_SUM_TOLERANCE_PERCENT || sum <= 0.0)
            t.fail(row, 2,
                   fmt::format("zone shares of {} sum to {}, expected more than 0 and at most 100 "
                               "(percent of the installed power)",
                               quote_value(a.name), sum));
        in.areas.push_back(a);
    }
}

void load_ambient(const CsvTable& t, Inputs& in) {
    static constexpr std::array<std::string_view, 4> header{"zone", "month", "hour", "temp_c"};
    t.expect_header(header);
    std::map<std::string, std::array<std::array<int, 24>, 12>> seen_line;
    for (const CsvRow& row : t.rows()) {
        const std::string& zone = t.text(row, 0);
        const int month = t.integer_in(row, 1, 1, 12);
        const int hour = t.integer_in(row, 2, 0, 23);
        const double temp = t.number_in(row, 3, -60.0, 60.0);
        int& first = seen_line[zone][month - 1][hour];
        if (first != 0)
            t.fail(row, 0,
                   "zone " + quote_value(zone) + ", month " + std::to_string(month) + ", hour " +
                       std::to_string(hour) + " appears twice (first on line " +
                       std::to_string(first) + ")");
        first = row.line;
        in.ambient_c[zone][month - 1][hour] = temp;
    }
    for (const auto& [zone, months] : seen_line)
        for (int m = 0; m < 12; ++m)
            for (int h = 0; h < 24; ++h)
                if (months[m][h] == 0)
                    t.fail_file("zone " + quote_value(zone) + " has no row for month " +
                                std::to_string(m + 1) + ", hour " + std::to_string(h) +
                                "; expected 24 hours for each of the 12 months");
}

void load_cold_water(const CsvTable& t, Inputs& in) {
    static constexpr std::array<std::string_view, 2> header{"month", "cold_water_c"};
    t.expect_header(header);
    std::array<int, 12> seen{};
    for (const CsvRow& row : t.rows()) {
        const int month = t.integer_in(row, 0, 1, 12);
        if (seen[month - 1] != 0)
            t.fail(row, 0,
                   "month " + std::to_string(month) + " appears twice (first on line " +
                       std::to_string(seen[month - 1]) + ")");
        seen[month - 1] = row.line;
        in.cold_water_line[month - 1] = row.line;
        in.cold_water_c[month - 1] = t.number_in(row, 1, 0.0, 60.0);
    }
    for (int m = 0; m < 12; ++m)
        if (seen[m] == 0)
            t.fail_file("no row for month " + std::to_string(m + 1) + "; expected months 1..12");
}

void load_hot_water(const CsvTable& t, Inputs& in) {
    static constexpr std::array<std::string_view, 2> header{"hour", "share_percent"};
    t.expect_header(header);
    std::array<int, 24> seen{};
    double sum = 0.0;
    for (const CsvRow& row : t.rows()) {
        const int hour = t.integer_in(row, 0, 0, 23);
        if (seen[hour] != 0)
            t.fail(row, 0,
                   "hour " + std::to_string(hour) + " appears twice (first on line " +
                       std::to_string(seen[hour]) + ")");
        seen[hour] = row.line;
        in.hot_water_share_percent[hour] = t.number_in(row, 1, 0.0, 100.0);
        sum += in.hot_water_share_percent[hour];
    }
    for (int h = 0; h < 24; ++h)
        if (seen[h] == 0)
            t.fail_file("no row for hour " + std::to_string(h) + "; expected hours 0..23");
    if (std::abs(sum - 100.0) > SHARE_SUM_TOLERANCE_PERCENT)
        t.fail_file(fmt::format("shares sum to {} %, expected 100 (within {})", sum,
                                SHARE_SUM_TOLERANCE_PERCENT));
    for (double& s : in.hot_water_share_percent) s *= 100.0 / sum;
}

// The few areas closest to an unknown name (all of them when the table is short): a bounded
// hint, never the whole table.
std::string known_areas_hint(const std::string& name, const std::vector<std::string>& areas) {
    constexpr std::size_t SHOWN = 5;
    std::vector<std::string> quoted;
    for (const std::string& a : closest_names(name, areas, SHOWN)) quoted.push_back(quote_value(a));
    const std::string list = fmt::format("{}", fmt::join(quoted, ", "));
    if (areas.size() <= SHOWN) return " (it has " + list + ")";
    return fmt::format(" (it has {} areas; the closest: {})", areas.size(), list);
}

}  // namespace

const Area& Inputs::area(const std::string& name) const {
    for (const Area& a : areas)
        if (a.name == name) return a;
    throw std::out_of_range("no area " + name);
}

Inputs read_inputs(const Scenario& s) {
    Inputs in;
    auto read = [&](const char* role, const std::filesystem::path& p) {
        CsvTable t = CsvTable::read(p);
        in.checksums.push_back({role, p.string(), t.sha256()});
        return t;
    };
    in.classes = load_classes(read("classes", s.data().classes_csv));
    load_areas(read("areas", s.data().areas_csv), in);
    load_ambient(read("ambient", s.data().ambient_csv), in);
    load_cold_water(read("cold_water", s.data().cold_water_csv), in);
    load_hot_water(read("hot_water_share", s.data().hot_water_share_csv), in);
    in.products = scenario_products(s);
    for (const Product& p : in.products)
        in.checksums.push_back({"product", p.file.string(), sha256_file_hex(p.file)});
    return in;
}

std::string inputs_key(const Scenario& s) {
    // scenario_products() resolves a product's name against the scenario's folder (or the
    // data folder, the same for the whole process).
    const std::string products = s.dispatch().present
                                     ? fmt::format("{}\n{}", s.file.parent_path().string(),
                                                   fmt::join(s.dispatch().dispatch_products, "\n"))
                                     : std::string();
    return fmt::format("{}\n{}\n{}\n{}\n{}\n{}", s.data().classes_csv.string(),
                       s.data().areas_csv.string(), s.data().ambient_csv.string(),
                       s.data().cold_water_csv.string(), s.data().hot_water_share_csv.string(),
                       products);
}

void check_inputs(const Scenario& s, const Inputs& in) {
    std::vector<std::string> area_names;
    for (const Area& a : in.areas) area_names.push_back(a.name);
    for (const std::string& name : s.run().areas) {
        const auto it = std::find(area_names.begin(), area_names.end(), name);
        if (it == area_names.end())
            throw InputError(s.source_of("run.areas").where, s.source_of("run.areas").line, 0,
                             "unknown area " + quote_value(name) + did_you_mean(name, area_names) +
                                 "; expected an area of " + printable(s.data().areas_csv.string()) +
                                 known_areas_hint(name, area_names),
                             "run.areas");
        const Area& a = in.area(name);
        for (std::size_t z = 0; z < in.zones.size(); ++z)
            if (a.zone_percent[z] > 0.0 && !in.ambient_c.contains(in.zones[z]))
                throw InputError(s.data().ambient_csv.string(), 0, 0,
                                 "no ambient temperatures for zone " + quote_value(in.zones[z]) +
                                     ", which area " + quote_value(name) + " uses");
    }
    // Physical guards (docs/model.md §13): the mixing rule (6) needs T_o < T* < T_max.
    for (int month : s.run().months) {
        const double cold = in.cold_water_c[month - 1];
        if (cold >= s.thermal().desired_temp_c)
            throw InputError(s.data().cold_water_csv.string(), in.cold_water_line[month - 1], 0,
                             fmt::format("cold water of month {} is {} degC, at or above T* = {} "
                                         "degC: users would need no hot water; expected T_o < T*",
                                         month, cold, s.thermal().desired_temp_c));
    }
    // Explicit Euler with t_s = 60 s drains at most w_max/V of the tank per minute per draw;
    // at or above 1 the step overshoots T_o and the model stops making sense.
    for (const EwhClass& c : in.classes) {
        if (s.demand().draw_max_flow_lpm * s.water().step_s / 60.0 >= c.capacity_l)
            throw InputError(
                s.data().classes_csv.string(), c.line, 0,
                fmt::format("class {} ({} l): a draw of {} l/min replaces the whole tank within "
                            "one minute, so the one-minute Euler step overshoots the cold-water "
                            "temperature; expected capacity_l > demand.draw_flow_lpm[1]",
                            quote_value(c.name), c.capacity_l, s.demand().draw_max_flow_lpm));
    }
    // eq. (5) must stay within the draw slots of the random streams; checked here, with the
    // other input checks, rather than when the simulation starts.
    const DrawModel check(s, in.hot_water_share_percent);
}

Inputs load_inputs(const Scenario& s) {
    Inputs in = read_inputs(s);
    check_inputs(s, in);
    return in;
}

}  // namespace ewhflex
