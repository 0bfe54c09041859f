// The arguments of the Python functions that are not scenario keys (threads=, arch=), checked
// as the command line checks its options of the same names: the same ranges
// (thread_limits.hpp, the kernel table) and message form, with an InputError that names the
// Python argument. Scenario keys (heaters=, seed=, ...) are overrides (py_scenario.hpp).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "kernel_table.hpp"

namespace ewhflex::python {

// `value` as a whole number in [lo, hi] (a Python int or anything with __index__, never a
// bool); otherwise InputError(label).
long long whole_argument(const pybind11::handle& value, const std::string& label, long long lo,
                         long long hi);

// threads=: None for every core, else 1..MAX_THREADS.
int threads_argument(const pybind11::handle& value);

// arch=: None or a kernel name, as --arch (EWHFLEX_ARCH when None).
const kernels::Kernel& kernel_argument(const pybind11::handle& value);

}  // namespace ewhflex::python
