#include <asm/hwcap.h>
#include <sys/auxv.h>

#include <stdexcept>
#include <string>

#include "cpu_features.hpp"

namespace ewhflex::kernels {

bool aarch64_supports(std::string_view isa_list) {
    const unsigned long hwcap = getauxval(AT_HWCAP);
    bool all = true;
    while (!isa_list.empty()) {
        const std::size_t comma = isa_list.find(',');
        const std::string_view name = isa_list.substr(0, comma);
        isa_list = comma == std::string_view::npos ? "" : isa_list.substr(comma + 1);
        unsigned long bit = 0;
        if (name == "fp") bit = HWCAP_FP;
        if (name == "asimd") bit = HWCAP_ASIMD;
        if (bit == 0)
            throw std::logic_error("aarch64 capability '" + std::string(name) +
                                   "' has no CPU check (kernels/cpu_aarch64.cpp)");
        all = all && (hwcap & bit) != 0;
    }
    return all;
}

}  // namespace ewhflex::kernels
