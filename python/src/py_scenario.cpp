#include "py_scenario.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "input_error.hpp"
#include "scenario_override.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"

namespace ewhflex::python {
namespace py = pybind11;

namespace {

// An integer by __index__ (Python's int and numpy's integers), within TOML's 64 bits.
std::unique_ptr<toml::node> integer_node(const py::handle& value, const std::string& label) {
    const auto number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    if (!number) throw py::error_already_set();
    int overflow = 0;
    const long long n = PyLong_AsLongLongAndOverflow(number.ptr(), &overflow);
    if (overflow != 0)
        throw InputError(label, 0, 0,
                         beyond_64_bits(quote_value(py::repr(number).cast<std::string>())));
    return std::make_unique<toml::value<std::int64_t>>(n);
}

std::unique_ptr<toml::node> to_node(const py::handle& value, const std::string& label) {
    if (py::isinstance<py::bool_>(value))
        return std::make_unique<toml::value<bool>>(value.cast<bool>());
    if (py::isinstance<py::str>(value))
        return std::make_unique<toml::value<std::string>>(value.cast<std::string>());
    if (py::hasattr(value, "__fspath__"))
        return std::make_unique<toml::value<std::string>>(
            py::str(value.attr("__fspath__")()).cast<std::string>());
    // A list, a tuple or another sequence (a range, a numpy array: before __index__, which a
    // one-element array also has), never bytes.
    if (py::isinstance<py::sequence>(value) && !py::isinstance<py::bytes>(value)) {
        auto array = std::make_unique<toml::array>();
        for (const py::handle item : value)
            to_node(item, label)->visit([&](const auto& v) { array->push_back(v); });
        return array;
    }
    if (PyIndex_Check(value.ptr())) return integer_node(value, label);
    if (py::isinstance<py::float_>(value))  // numpy's float64 too
        return std::make_unique<toml::value<double>>(value.cast<double>());
    throw InputError(label, 0, 0,
                     "cannot use a value of type " +
                         std::string(py::str(value.get_type().attr("__name__"))) +
                         "; expected a bool, number, string, path or a list of them");
}

}  // namespace

ScenarioOverride python_override(const std::string& dotted, const py::handle& value,
                                 const std::string& label) {
    const toml::value<bool> here;  // no source position: errors name `label` without a line
    const auto [table, key] = split_override_key(dotted, here, label);
    return {table, key, resolve_override(table, *to_node(value, label), "."), {label, 0}};
}

PyScenario PyScenario::load(const std::filesystem::path& file) {
    PyScenario s;
    s.file_ = file;
    s.root_ = parse_scenario_file(file);
    s.resolved_ = scenario_from_table(s.root_, file);
    return s;
}

void PyScenario::set(const std::string& dotted, const py::handle& value, const std::string& label) {
    const std::string where = label.empty() ? "set(\"" + dotted + "\")" : label;
    std::vector<ScenarioOverride> overrides = overrides_;
    ScenarioOverride given = python_override(dotted, value, where);
    std::erase_if(overrides, [&](const ScenarioOverride& o) {
        return o.table == given.table && o.key == given.key;
    });
    overrides.push_back(std::move(given));
    try {
        // Every value set so far keeps its call as its place, so that a check made later (an
        // unknown area when the inputs are read) names the call that set it, not the file.
        resolved_ = scenario_with_overrides(root_, file_, overrides);
    } catch (const InputError& e) {
        // A rule between keys that fails on a key the file does not hold has no line in the
        // file; point at the call instead. An error already located keeps its place.
        if (e.line() > 0 || e.file() != file_.string()) throw;
        throw InputError(where, 0, 0, e.message(), e.key());
    }
    overrides_ = std::move(overrides);
}

std::vector<std::tuple<std::string, std::string, std::string, bool>> PyScenario::parameters()
    const {
    std::vector<std::tuple<std::string, std::string, std::string, bool>> out;
    for (const ScenarioParam& p : scenario_params()) {
        // Only what the scenario holds, so that to_toml() reads back as the same scenario.
        if (!scenario_holds(p, resolved_)) continue;
        out.emplace_back(p.table, p.key, param_value_json(p, resolved_),
                         std::holds_alternative<Field<std::filesystem::path>>(p.member));
    }
    return out;
}

void bind_scenario(py::module_& m) {
    py::class_<PyScenario>(m, "_Scenario")
        .def_static("load", &PyScenario::load, py::arg("path"))
        .def("set", &PyScenario::set, py::arg("key"), py::arg("value"), py::arg("label") = "")
        .def("parameters", &PyScenario::parameters)
        .def_property_readonly("file", [](const PyScenario& s) { return s.resolved().file; })
        .def("__copy__", [](const PyScenario& s) { return PyScenario(s); });
}

}  // namespace ewhflex::python
