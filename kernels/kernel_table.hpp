// The table of compiled kernels and the choice among them: the best one the CPU and the
// operating system support, unless --arch or EWHFLEX_ARCH names one.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "heater_block.hpp"

namespace ewhflex::kernels {

struct Kernel {
    std::string_view name;  // "reference", "avx2", "avx512bw", "neon64"
    int lanes;              // heaters per vector register
    StepBlockFn step_block;
    StepTransitionFn step_transition;
    PhiloxBatchFn philox_batch;
    ControllerCodesFn controller_codes;
    // What the processor must support: `check` (cpu_features.hpp, compiled for the target's
    // baseline) of `isa`, exactly the extensions the kernel's flags enable.
    bool (*check)(std::string_view isa);
    std::string_view isa;
    bool available() const { return check(isa); }
};

// Best first; the reference is last and always available.
std::span<const Kernel> kernel_table();

// A kernel request that is unknown or unavailable here. `origin` is what made the request
// (the command line's --arch, Python's arch=, or EWHFLEX_ARCH), `reason` what is wrong and
// which kernels there are; what() is "origin: reason".
class KernelChoiceError : public std::invalid_argument {
  public:
    KernelChoiceError(std::string origin, std::string reason)
        : std::invalid_argument(origin + ": " + reason),
          origin_(std::move(origin)),
          reason_(std::move(reason)) {}
    const std::string& origin() const { return origin_; }
    const std::string& reason() const { return reason_; }

  private:
    std::string origin_, reason_;
};

// The kernel named `requested`, or the best available one when it is empty. The environment
// variable EWHFLEX_ARCH is the fallback request. Throws KernelChoiceError naming `option`
// (or EWHFLEX_ARCH) and the known and available kernels when the request is unknown or
// unavailable here.
const Kernel& select_kernel(std::string_view requested, std::string_view option = "--arch");

std::string available_kernel_names();

}  // namespace ewhflex::kernels
