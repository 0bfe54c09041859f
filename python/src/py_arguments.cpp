#include "py_arguments.hpp"

#include <tbb/info.h>

#include "input_error.hpp"
#include "thread_limits.hpp"

namespace ewhflex::python {
namespace py = pybind11;

namespace {

std::string type_name(const py::handle& value) {
    return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

// The value as Python writes it (repr: a string keeps its quotes), escaped and bounded as
// messages quote values.
std::string python_text(const py::handle& value) {
    const std::string text = py::repr(value).cast<std::string>();
    return printable(std::string_view(text).substr(0, MAX_QUOTED_BYTES)) +
           (text.size() > MAX_QUOTED_BYTES ? "..." : "");
}

}  // namespace

long long whole_argument(const py::handle& value, const std::string& label, long long lo,
                         long long hi) {
    const std::string range = "expected " + std::to_string(lo) + " to " + std::to_string(hi);
    if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
        throw InputError(label, 0, 0,
                         "value " + python_text(value) + " of type " + type_name(value) +
                             " is not a whole number; " + range);
    const auto number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    if (!number) throw py::error_already_set();
    int overflow = 0;
    const long long n = PyLong_AsLongLongAndOverflow(number.ptr(), &overflow);
    if (overflow != 0 || n < lo || n > hi)
        throw InputError(label, 0, 0,
                         "value " + quote_value(py::repr(number).cast<std::string>()) +
                             " is out of range; " + range);
    return n;
}

int threads_argument(const py::handle& value) {
    if (value.is_none()) return tbb::info::default_concurrency();
    return int(whole_argument(value, "threads=", MIN_THREADS, MAX_THREADS));
}

const kernels::Kernel& kernel_argument(const py::handle& value) {
    if (!value.is_none() && !py::isinstance<py::str>(value))
        throw InputError("arch=", 0, 0,
                         "value " + python_text(value) + " of type " + type_name(value) +
                             " is not a kernel name; expected a string such as \"best\" or one "
                             "that ewhflex.info() lists");
    try {
        return kernels::select_kernel(value.is_none() ? "" : value.cast<std::string>(), "arch=");
    } catch (const kernels::KernelChoiceError& e) {
        throw InputError(e.origin(), 0, 0, e.reason());
    }
}

}  // namespace ewhflex::python
