// The compiled part of the ewhflex package (ewhflex._ewhflex); the Python API around it is in
// the package's pure-Python files.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <tbb/info.h>

#include "cancel.hpp"
#include "data_location.hpp"
#include "input_error.hpp"
#include "kernel_table.hpp"
#include "py_battery.hpp"
#include "py_run.hpp"
#include "py_scenario.hpp"
#include "py_tables.hpp"

namespace py = pybind11;

namespace {

py::dict info() {
    py::list kernels;
    const ewhflex::kernels::Kernel& best = ewhflex::kernels::select_kernel("best");
    for (const ewhflex::kernels::Kernel& k : ewhflex::kernels::kernel_table()) {
        py::dict d;
        d["name"] = std::string(k.name);
        d["lanes"] = k.lanes;
        d["available"] = k.available();
        kernels.append(d);
    }
    py::dict out;
    out["version"] = EWHFLEX_VERSION;
    out["kernels"] = kernels;
    out["best"] = std::string(best.name);
    try {
        out["selected"] = std::string(ewhflex::kernels::select_kernel("").name);
    } catch (const std::invalid_argument& e) {  // a bad EWHFLEX_ARCH
        out["selected"] = py::none();
    }
    out["threads"] = tbb::info::default_concurrency();
    return out;
}

}  // namespace

PYBIND11_MODULE(_ewhflex, m) {
    m.doc() = "ewhflex engine (compiled part); use the ewhflex package";
    // ewhflex.InputError is a ValueError with file, line, column and message attributes; its
    // text is what the CLI prints after "ewhflex: error: ".
    static py::exception<ewhflex::InputError> input_error(m, "InputError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const ewhflex::InputError& e) {
            py::object error = py::handle(input_error.ptr())(e.what());
            error.attr("file") = e.file();
            error.attr("line") = e.line();
            error.attr("column") = e.column();
            error.attr("message") = e.message();
            PyErr_SetObject(input_error.ptr(), error.ptr());
        } catch (const ewhflex::Cancelled&) {
            PyErr_SetNone(PyExc_KeyboardInterrupt);
        }
    });
    // The Python half of the package raises its InputErrors through here, so that they have
    // the same text and attributes as the engine's.
    m.def(
        "raise_input_error",
        [](const std::string& where, const std::string& message) {
            throw ewhflex::InputError(where, 0, 0, message);
        },
        py::arg("where"), py::arg("message"));
    m.def("info", &info);
    m.def("set_data_dir", &ewhflex::set_data_dir_option, py::arg("path"),
          "The data folder the engine uses (its --data-dir); call before the first run.");
    ewhflex::python::bind_scenario(m);
    ewhflex::python::bind_run(m);
    ewhflex::python::bind_battery(m);
    ewhflex::python::bind_tables(m);
}
