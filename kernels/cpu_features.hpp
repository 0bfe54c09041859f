// What the processor and the operating system support, for the kernel table. One file per
// processor family defines its function (cpu_x86.cpp, cpu_aarch64.cpp); a build compiles
// only its own family's, and the kernel table calls only that one.
#pragma once

#include <string_view>

namespace ewhflex::kernels {

// x86-64: every extension in the comma-separated list, named as GCC's -m options name them
// (kernels/CMakeLists.txt passes the same list as the kernel's flags), is reported by CPUID,
// and the OS saves the vector state it needs (XCR0). Throws std::logic_error on a name it
// does not know: the build and this check would then disagree.
bool x86_supports(std::string_view isa_list);

// AArch64: the kernel's fp and asimd capabilities (getauxval(AT_HWCAP)).
bool aarch64_has_asimd();

}  // namespace ewhflex::kernels
