// Values of a scenario parameter made from its descriptor alone, so that the tests over every
// parameter (test_scenario_params.cpp) cover a new key without being edited: a nudged value
// (valid and different from the current one), and the TOML text of a number at or beyond a
// bound.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "room_table.hpp"
#include "scenario_params.hpp"

namespace ewhflex::test {

// A number moved by about a tenth, staying inside [lo, hi]; integers move by one.
inline double nudged_number(double v, double lo, double hi, bool integer) {
    double next = integer ? v + 1 : (v != 0.0 ? v * 1.1 : lo + (hi - lo) / 10.0);
    if (next > hi) next = integer ? v - 1 : v - (v - lo) / 10.0;
    if (next < lo) next = v + (hi - v) / 10.0;  // a negative value at its lower bound
    return std::clamp(next, lo, hi);
}

// `s` with parameter `p` nudged: every number of it moved (pairs stay ordered), a list of
// strings cut to its first element (or, if it has one, replaced by `other`'s), a file
// replaced by a copy in `dir` (same content, other path).
inline Scenario nudged(const ScenarioParam& p, const Scenario& s, const Scenario& other,
                       const std::filesystem::path& dir) {
    Scenario out = s;
    const auto num = [&](double v, bool integer) { return nudged_number(v, p.lo, p.hi, integer); };
    std::visit(
        Overloaded{
            [&](Field<double> m) { out.tables().*m = num(s.tables().*m, false); },
            [&](Field<Range> m) {
                out.tables().*m = {num((s.tables().*m).lo, false), num((s.tables().*m).hi, false)};
                if ((out.tables().*m).lo > (out.tables().*m).hi)
                    (out.tables().*m).lo = (out.tables().*m).hi;
            },
            [&](RealPair m) {
                out.tables().*m.lo = num(s.tables().*m.lo, false);
                out.tables().*m.hi = std::max(out.tables().*m.lo, num(s.tables().*m.hi, false));
            },
            [&](IntPair m) {
                out.tables().*m.lo = int(num(s.tables().*m.lo, true));
                out.tables().*m.hi = std::max(out.tables().*m.lo, int(num(s.tables().*m.hi, true)));
            },
            [&](Field<std::vector<int>> m) {
                for (int& v : out.tables().*m) v = int(num(v, true));
            },
            [&](Field<std::vector<std::string>> m) {
                out.tables().*m = (s.tables().*m).size() > 1 ? std::vector{(s.tables().*m).front()}
                                                             : other.tables().*m;
            },
            [&](Field<std::filesystem::path> m) {
                out.tables().*m = dir / ("copy_of_" + (s.tables().*m).filename().string());
                std::filesystem::copy_file(s.tables().*m, out.tables().*m,
                                           std::filesystem::copy_options::overwrite_existing);
            },
            [&](auto m) {
                using T = std::remove_reference_t<decltype(out.tables().*m)>;
                out.tables().*m = T(num(double(s.tables().*m), true));
            },
        },
        p.member);
    return out;
}

inline bool is_integer_param(const ScenarioParam& p) {
    return std::holds_alternative<Field<std::uint32_t>>(p.member) ||
           std::holds_alternative<Field<long>>(p.member) ||
           std::holds_alternative<Field<int>>(p.member) ||
           std::holds_alternative<IntPair>(p.member) ||
           std::holds_alternative<Field<std::vector<int>>>(p.member);
}

inline bool is_pair_param(const ScenarioParam& p) {
    return std::holds_alternative<Field<Range>>(p.member) ||
           std::holds_alternative<RealPair>(p.member) || std::holds_alternative<IntPair>(p.member);
}

// A TOML number: integers as integers, reals with all 17 digits and a decimal point.
inline std::string toml_number(const ScenarioParam& p, double v) {
    if (is_integer_param(p)) return std::to_string(static_cast<long long>(v));
    std::string t = fmt::format("{:.17g}", v);
    if (t.find_first_of(".e") == std::string::npos) t += ".0";
    return t;
}

// The smallest step that leaves the allowed range: one for integers, a part in 10^9 of the
// bound (at least 10^-9) for reals.
inline double beyond_step(const ScenarioParam& p, double bound) {
    return is_integer_param(p) ? 1.0 : std::max(std::abs(bound), 1.0) * 1e-9;
}

// The TOML value of parameter `p` holding the numbers `a` and `b`: `a` alone for a scalar,
// [a, b] for a pair, [a, b] as a list (a list's elements need no order).
inline std::string toml_value(const ScenarioParam& p, double a, double b) {
    const bool list = std::holds_alternative<Field<std::vector<int>>>(p.member);
    if (is_pair_param(p) || list) return "[" + toml_number(p, a) + ", " + toml_number(p, b) + "]";
    return toml_number(p, a);
}

}  // namespace ewhflex::test
