#include <asm/hwcap.h>
#include <sys/auxv.h>

#include "cpu_features.hpp"

namespace ewhflex::kernels {

bool aarch64_has_asimd() {
    const unsigned long hwcap = getauxval(AT_HWCAP);
    return (hwcap & HWCAP_FP) && (hwcap & HWCAP_ASIMD);
}

}  // namespace ewhflex::kernels
