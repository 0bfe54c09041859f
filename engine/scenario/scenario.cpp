#include "scenario.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "condition_kinds.hpp"
#include "data_location.hpp"
#include "file_access.hpp"
#include "input_error.hpp"
#include "scenario_params.hpp"
#include "scenario_tables.hpp"
#include "scenario_toml.hpp"
#include "suggest.hpp"
#include "toml_nesting.hpp"

namespace ewhflex {
namespace {

// The schema: every table and key a scenario may contain, from the parameter descriptors.
const std::map<std::string, std::vector<std::string>>& schema() {
    static const std::map<std::string, std::vector<std::string>> s = [] {
        std::map<std::string, std::vector<std::string>> tables;
        for (const ScenarioParam& p : scenario_params()) tables[p.table].push_back(p.key);
        return tables;
    }();
    return s;
}

class Reader {
  public:
    Reader(std::string file, const toml::table& root, const GivenKeys& given,
           std::map<std::string, Scenario::Source>& sources)
        : file_(std::move(file)), root_(root), given_(given), sources_(sources) {}

    void check_keys() const {
        for (const auto& [table_key, node] : root_) {
            const std::string table(table_key.str());
            const auto it = schema().find(table);
            std::vector<std::string> tables;
            for (const auto& [name, keys] : schema()) tables.push_back(name);
            if (it == schema().end())
                fail(node, "unknown table " + quote_value(table) + did_you_mean(table, tables) +
                               "; expected one of: " + join(tables));
            if (!node.is_table())
                fail(node, quote_value(table) + " must be a table ([" + table + "])", table);
            for (const auto& [key, value] : *node.as_table()) {
                const std::string k(key.str());
                if (std::find(it->second.begin(), it->second.end(), k) == it->second.end())
                    fail(value, "unknown key " + quote_value(table + "." + k) +
                                    did_you_mean(k, it->second) +
                                    "; expected one of: " + join(it->second));
            }
        }
    }

    template <class Int>
    void integer(const char* table, const char* key, Int& out, long long lo, long long hi) const {
        const toml::node* n = find(table, key);
        if (!n) return;
        // Ask for the integer only of an integer node: toml++ would convert a float without a
        // range check (1e308 -> int64 is undefined behaviour; found by fuzz_scenario).
        if (!n->is_integer())
            fail(*n,
                 fmt::format("{} = {} is not a whole number; expected {} to {}", name(table, key),
                             shown(*n), lo, hi),
                 name(table, key));
        const std::int64_t* v = &n->as_integer()->get();
        if (*v < lo || *v > hi)
            fail(*n,
                 fmt::format("{} = {} is out of range, expected {} to {}", name(table, key), *v, lo,
                             hi),
                 name(table, key));
        out = Int(*v);
    }

    void real(const char* table, const char* key, double& out, double lo, double hi) const {
        const toml::node* n = find(table, key);
        if (n) out = real_value(*n, name(table, key), lo, hi, name(table, key));
    }

    void range(const char* table, const char* key, Range& out, double lo, double hi) const {
        const toml::node* n = find(table, key);
        if (!n) return;
        const toml::array* a = n->as_array();
        if (!a || a->size() != 2)
            fail(*n, name(table, key) + " must be a pair [low, high]", name(table, key));
        out = {real_value(*a->get(0), name(table, key) + "[0]", lo, hi, name(table, key)),
               real_value(*a->get(1), name(table, key) + "[1]", lo, hi, name(table, key))};
        if (out.lo > out.hi) fail(*n, name(table, key) + ": low is above high", name(table, key));
    }

    void int_range(const char* table, const char* key, int& lo_out, int& hi_out, int lo,
                   int hi) const {
        const toml::node* n = find(table, key);
        if (!n) return;
        const std::vector<int> v = ints(*n, name(table, key), lo, hi);
        if (v.size() != 2)
            fail(*n, name(table, key) + " must be a pair [low, high]", name(table, key));
        if (v[0] > v[1]) fail(*n, name(table, key) + ": low is above high", name(table, key));
        lo_out = v[0];
        hi_out = v[1];
    }

    void int_list(const char* table, const char* key, std::vector<int>& out, int lo, int hi) const {
        const toml::node* n = find(table, key);
        if (!n) return;
        out = ints(*n, name(table, key), lo, hi);
        if (out.empty()) fail(*n, name(table, key) + " must not be empty", name(table, key));
        refuse_repeats(*n, out, name(table, key), [](int v) { return std::to_string(v); });
    }

    void string_list(const char* table, const char* key, std::vector<std::string>& out) const {
        const toml::node* n = find(table, key);
        if (!n) return;
        const toml::array* a = n->as_array();
        if (!a) fail(*n, name(table, key) + " must be an array of strings", name(table, key));
        out.clear();
        for (const toml::node& e : *a) {
            if (!e.is_string())
                fail(e, name(table, key) + " must contain only strings", name(table, key));
            out.push_back(*e.value<std::string>());
        }
        if (out.empty()) fail(*n, name(table, key) + " must not be empty", name(table, key));
        refuse_repeats(*n, out, name(table, key),
                       [](const std::string& v) { return quote_value(v); });
    }

    // The first value of the array `n` that repeats an earlier one, at its own position and
    // named with the line of its first occurrence.
    template <class T, class Show>
    void refuse_repeats(const toml::node& n, const std::vector<T>& values, const std::string& what,
                        const Show& show) const {
        std::map<T, std::size_t> first;
        const toml::array& elements = *n.as_array();
        for (std::size_t i = 0; i < values.size(); ++i) {
            const auto [it, fresh] = first.emplace(values[i], i);
            if (fresh) continue;
            const auto& at = elements[it->second].source().begin;
            fail(elements[i],
                 what + " lists " + show(values[i]) + " twice" +
                     (at.line > 0 ? fmt::format(" (first at {}:{})", at.line, at.column)
                                  : std::string()) +
                     "; expected each value once",
                 what);
        }
    }

    void path(const char* table, const char* key, std::filesystem::path& out,
              const std::filesystem::path& dir) const {
        const toml::node* n = find(table, key);
        if (!n) return;
        if (!n->is_string())
            fail(*n, name(table, key) + " must be a string (a file path)", name(table, key));
        const std::string& written = n->as_string()->get();
        const std::filesystem::path p = (dir / written).lexically_normal();
        if (auto problem = regular_file_problem(p))
            fail(*n,
                 name(table, key) + " = " + quote_value(written) + ": " +
                     (*problem == "not found" ? "file not found" : *problem) + " (resolved to " +
                     printable(p.string()) + ")",
                 name(table, key));
        if (utf8_valid_prefix(p.native()) != p.native().size())
            fail(*n,
                 name(table, key) + " = " + quote_value(written) +
                     " is not UTF-8; expected a "
                     "UTF-8 file name",
                 name(table, key));
        out = p;
    }

    // One parameter by its descriptor's member type.
    void read(const ScenarioParam& p, Scenario& s, const std::filesystem::path& dir) const {
        const auto lo = static_cast<long long>(p.lo);
        const auto hi = static_cast<long long>(p.hi);
        std::visit(
            Overloaded{
                [&](Field<double> m) { real(p.table, p.key, s.tables().*m, p.lo, p.hi); },
                [&](Field<Range> m) { range(p.table, p.key, s.tables().*m, p.lo, p.hi); },
                [&](IntPair m) {
                    int_range(p.table, p.key, s.tables().*m.lo, s.tables().*m.hi, int(lo), int(hi));
                },
                [&](RealPair m) {
                    Range r{s.tables().*m.lo, s.tables().*m.hi};
                    range(p.table, p.key, r, p.lo, p.hi);
                    s.tables().*m.lo = r.lo;
                    s.tables().*m.hi = r.hi;
                },
                [&](Field<std::vector<int>> m) {
                    int_list(p.table, p.key, s.tables().*m, int(lo), int(hi));
                },
                [&](Field<std::vector<std::string>> m) {
                    string_list(p.table, p.key, s.tables().*m);
                },
                [&](Field<std::filesystem::path> m) { path(p.table, p.key, s.tables().*m, dir); },
                [&](auto m) { integer(p.table, p.key, s.tables().*m, lo, hi); },
            },
            p.member);
    }

  private:
    static std::string name(const char* table, const char* key) {
        return std::string(table) + "." + key;
    }
    static std::string join(const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
        return s;
    }

    const toml::node* find(const char* table, const char* key) const {
        const toml::table* t = root_[table].as_table();
        const toml::node* n = t ? t->get(key) : nullptr;
        if (!n) return n;
        const auto it = given_.find(name(table, key));
        sources_[name(table, key)] =
            it != given_.end() ? it->second : Scenario::Source{file_, int(n->source().begin.line)};
        return n;
    }

    double real_value(const toml::node& n, const std::string& what, double lo, double hi,
                      const std::string& key) const {
        const auto v = n.value<double>();  // accepts integers too
        if (!(n.is_floating_point() || n.is_integer()) || !v)
            fail(n, what + " must be a number", key);
        if (!std::isfinite(*v)) fail(n, what + " must be a finite number", key);
        if (*v < lo || *v > hi)
            fail(n, fmt::format("{} = {} is out of range, expected {} to {}", what, *v, lo, hi),
                 key);
        return *v;
    }

    std::vector<int> ints(const toml::node& n, const std::string& what, int lo, int hi) const {
        const toml::array* a = n.as_array();
        if (!a) fail(n, what + " must be an array of whole numbers", what);
        std::vector<int> out;
        for (const toml::node& e : *a) {
            if (!e.is_integer())
                fail(e,
                     what + " contains " + shown(e) + ", expected whole numbers " +
                         std::to_string(lo) + " to " + std::to_string(hi),
                     what);
            const std::int64_t* v = &e.as_integer()->get();
            if (*v < lo || *v > hi)
                fail(e,
                     what + " contains " + std::to_string(*v) + ", expected " + std::to_string(lo) +
                         " to " + std::to_string(hi),
                     what);
            out.push_back(int(*v));
        }
        return out;
    }

    // A value as messages quote it: a string quoted and escaped, a number as its shortest
    // round trip (with ".0" when it is whole, so that 1000.0 is not mistaken for 1000).
    static std::string shown(const toml::node& n) {
        if (n.is_string()) return quote_value(*n.value<std::string>());
        if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
        if (n.is_integer()) return std::to_string(*n.value<std::int64_t>());
        if (n.is_floating_point()) {
            std::string text = fmt::format("{}", *n.value<double>());
            if (text.find_first_of(".eina") == std::string::npos) text += ".0";
            return text;
        }
        return n.is_array() ? "an array" : "a table or date";
    }

    // At the value's line and column in the file, or where its key was given.
    [[noreturn]] void fail(const toml::node& n, const std::string& msg,
                           const std::string& key = {}) const {
        if (const auto it = given_.find(key); it != given_.end())
            throw InputError(it->second.where, it->second.line, 0, msg, key);
        const auto& src = n.source();
        throw InputError(file_, int(src.begin.line), int(src.begin.column), msg, key);
    }

    std::string file_;
    const toml::table& root_;
    const GivenKeys& given_;
    std::map<std::string, Scenario::Source>& sources_;
};

// What [activation] and [dispatch] share: directions x starts (a list, or every k minutes)
// x windows, each followed by a horizon that may run at most into the next day.
struct WindowedTable {
    std::string table;  // "activation", "dispatch"
    std::string what;   // "an event", "a dispatch": what runs past the window
    const std::vector<std::string>& directions;
    int start_step_min;
    const std::vector<int>& windows_min;
    int horizon_min;
    std::string key(const char* k) const { return table + "." + k; }
};

template <class Fail>
void validate_windowed_table(const Scenario& s, const WindowedTable& w, const Fail& fail_at) {
    // start_step_min = 0 means "the start_min list" (docs/parameters.md), so only a positive
    // step beside a list is ambiguous.
    const std::string step = w.key("start_step_min"), list = w.key("start_min");
    if (w.start_step_min > 0 && s.sources.contains(list) && s.sources.contains(step))
        fail_at(step, step + " = " + std::to_string(w.start_step_min) + " beside " + list +
                          ": give either " + list + " (a list) or a positive " + step +
                          " (every k minutes), not both; start_step_min = 0 uses the "
                          "start_min list");
    for (const std::string& d : w.directions)
        if (!find_direction(d)) {
            std::vector<std::string> names;
            for (const DirectionKind& k : DIRECTION_KINDS)
                names.push_back(fmt::format("\"{}\"", k.name));
            fail_at(w.key("directions"),
                    fmt::format("{} contains '{}'; expected one or more of {}", w.key("directions"),
                                d, fmt::join(names, ", ")));
        }
    if (w.start_step_min > 0 && 1440 % w.start_step_min != 0)
        fail_at(step, step + " = " + std::to_string(w.start_step_min) +
                          " does not divide the 1440 minutes of a day");
    for (int window : w.windows_min)
        if (window + w.horizon_min > 1440)
            fail_at(w.key("windows_min"),
                    w.key("windows_min") + " has " + std::to_string(window) + " min, and with " +
                        w.key("horizon_min") + " = " + std::to_string(w.horizon_min) +
                        " min exceeds 1440: " + w.what + " may run at most into the next day");
}

template <class Fail>
void validate_activation(const Scenario& s, const Fail& fail_at) {
    if (!s.activation().present) return;
    validate_windowed_table(
        s,
        {"activation", "an event", s.activation().activation_directions,
         s.activation().activation_start_step_min, s.activation().activation_windows_min,
         s.activation().activation_horizon_min},
        fail_at);
    for (int w : s.activation().activation_windows_min)
        if (s.activation().activation_ramp_min > w)
            fail_at("activation.ramp_min",
                    "activation.ramp_min = " + std::to_string(s.activation().activation_ramp_min) +
                        " is longer than the window of " + std::to_string(w) +
                        " min; expected every heater to switch before the release");
    if (s.activation().activation_release_min > s.activation().activation_horizon_min)
        fail_at(
            "activation.release_min",
            "activation.release_min = " + std::to_string(s.activation().activation_release_min) +
                " is longer than horizon_min = " +
                std::to_string(s.activation().activation_horizon_min));
}

template <class Fail>
void validate_dispatch(const Scenario& s, const Fail& fail_at) {
    if (!s.dispatch().present) return;
    validate_windowed_table(s,
                            {"dispatch", "a dispatch", s.dispatch().dispatch_directions,
                             s.dispatch().dispatch_start_step_min,
                             s.dispatch().dispatch_windows_min, s.dispatch().dispatch_horizon_min},
                            fail_at);
    if (s.dispatch().dispatch_rebound_cap != -1.0 && s.dispatch().dispatch_rebound_cap < 0.0)
        fail_at("dispatch.rebound_cap",
                fmt::format("dispatch.rebound_cap = {}; expected -1 (free release) or a share of "
                            "the bid from 0 to 10",
                            s.dispatch().dispatch_rebound_cap));
}

// Every `step` minutes of the day when step > 0, else the listed minutes, ascending.
std::vector<int> start_minutes(const std::vector<int>& listed, int step) {
    if (step > 0) {
        std::vector<int> all;
        for (int m = 0; m < 1440; m += step) all.push_back(m);
        return all;
    }
    std::vector<int> sorted = listed;
    std::sort(sorted.begin(), sorted.end());
    return sorted;
}

}  // namespace

std::vector<int> ActivationTable::activation_starts() const {
    return start_minutes(activation_start_min, activation_start_step_min);
}

std::vector<int> DispatchTable::dispatch_starts() const {
    return start_minutes(dispatch_start_min, dispatch_start_step_min);
}

std::filesystem::path default_scenario_path() {
    return data_dir().path / "scenarios" / "paper.toml";
}

Scenario load_scenario(const std::filesystem::path& file) {
    return scenario_from_table(parse_scenario_file(file), file);
}

toml::table parse_scenario_file(const std::filesystem::path& file) {
    if (auto problem = regular_file_problem(file))
        throw InputError(file.string(), 0, 0,
                         (*problem == "not found" ? "scenario file not found" : *problem) +
                             (problem->starts_with("is a folder") ? " (a scenario, TOML)" : ""));
    return parse_toml_file(file);
}

toml::table parse_toml_file(const std::filesystem::path& file) {
    return parse_toml_text(read_file(file), file);
}

toml::table parse_toml_text(const std::string& text, const std::filesystem::path& file) {
    check_toml_nesting(text, file.string());
    try {
        return toml::parse(text, file.string());
    } catch (const toml::parse_error& e) {
        throw InputError(file.string(), int(e.source().begin.line), int(e.source().begin.column),
                         "not valid TOML: " + printable(e.description()));
    }
}

const std::map<std::string, std::vector<std::string>>& scenario_schema() {
    return schema();
}

Scenario read_scenario_table(const toml::table& root, const std::filesystem::path& file,
                             const GivenKeys& given) {
    const std::string name = file.string();
    Scenario s;
    Reader r(name, root, given, s.sources);
    r.check_keys();

    s.file = file;
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    const std::filesystem::path& data = data_dir().path;
    s.data().classes_csv = data / "ewh_classes.csv";
    s.data().areas_csv = data / "areas.csv";
    s.data().ambient_csv = data / "ambient_zone_month_hour.csv";
    s.data().cold_water_csv = data / "cold_water_monthly.csv";
    s.data().hot_water_share_csv = data / "hot_water" / "en12831_3_zero_01_05.csv";

    for (const ScenarioParam& p : scenario_params()) r.read(p, s, dir);
    s.activation().present = root.contains("activation");
    s.dispatch().present = root.contains("dispatch");
    return s;
}

Scenario scenario_from_table(const toml::table& root, const std::filesystem::path& file,
                             const GivenKeys& given) {
    Scenario s = read_scenario_table(root, file, given);
    validate_scenario(s);
    return s;
}

void validate_scenario(const Scenario& s) {
    auto fail_at = [&](const std::string& key, const std::string& msg) {
        const Scenario::Source where = s.source_of(key);
        throw InputError(where.where, where.line, 0, msg, key);
    };
    const double delta = s.thermal().half_band_c();
    if (s.thermal().base_setpoint_c > s.thermal().max_temp_c - delta)
        fail_at("thermal.base_setpoint_c",
                fmt::format("thermal.base_setpoint_c = {} is above the max-OC set-point T_max - "
                            "deadband/2 = {}; expected base_setpoint_c <= max_temp_c - "
                            "deadband_c/2",
                            s.thermal().base_setpoint_c, s.thermal().max_temp_c - delta));
    if (s.thermal().desired_temp_c >= s.thermal().base_setpoint_c - delta)
        fail_at("thermal.desired_temp_c",
                fmt::format("thermal.desired_temp_c = {} is not below the base-OC lower "
                            "threshold {}; expected T* < base_setpoint_c - deadband_c/2",
                            s.thermal().desired_temp_c, s.thermal().base_setpoint_c - delta));
    if (s.room().room_min_c.hi > s.room().room_max_c.lo)
        fail_at("room.min_temp_c",
                "room.min_temp_c reaches above room.max_temp_c; expected min_temp_c[1] <= "
                "max_temp_c[0]");
    if (1440 % s.flexibility().start_step_min != 0)
        fail_at("flexibility.start_step_min",
                "flexibility.start_step_min = " + std::to_string(s.flexibility().start_step_min) +
                    " does not divide the 1440 minutes of a day");
    validate_activation(s, fail_at);
    validate_dispatch(s, fail_at);
}

}  // namespace ewhflex
