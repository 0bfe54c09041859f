// The arguments of the Python functions that are not scenario keys (threads=, arch=, and a
// sweep's heaters= and seed=), checked as the command line checks its options of the same
// names: the same ranges (thread_limits.hpp, the scenario descriptors) and message form, with
// an InputError that names the Python argument.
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

// The value of a scenario key given as a whole-number argument (a sweep's heaters=, seed=),
// in the key's range from its descriptor (scenario_params.cpp), as --heaters and --seed are.
long long key_argument(const pybind11::handle& value, const std::string& label,
                       const std::string& key);

}  // namespace ewhflex::python
