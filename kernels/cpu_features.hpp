// What the processor and the operating system support, for the kernel table. One file per
// processor family defines its function (cpu_x86.cpp, cpu_aarch64.cpp); a build compiles
// only its own family's, and only that family's kernel rows name it.
#pragma once

#include <string_view>

namespace ewhflex::kernels {

// x86-64: every extension in the comma-separated list, named as GCC's -m options name them
// (kernels/CMakeLists.txt passes the same list as the kernel's flags), is reported by CPUID,
// and the OS saves the vector state it needs (XCR0). Throws std::logic_error on a name it
// does not know: the build and this check would then disagree.
bool x86_supports(std::string_view isa_list);

// AArch64: every capability in the comma-separated list ("fp", "asimd") is reported by
// getauxval(AT_HWCAP). Throws std::logic_error on a name it does not know.
bool aarch64_supports(std::string_view isa_list);

}  // namespace ewhflex::kernels
