#include "kernel_table.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace ewhflex::kernels {

// Each kernel file defines its row; kernels/CMakeLists.txt names this build's rows, best first
// and the reference last (EWHFLEX_KERNEL_ROWS: "avx512bw_kernel,avx2_kernel,reference_kernel").
extern const Kernel EWHFLEX_KERNEL_ROWS;

std::span<const Kernel> kernel_table() {
    // Copied at the first call, from rows that are constants of their files: the same table
    // whenever it is first asked for, even while other files' statics are initialized.
    static const Kernel table[] = {EWHFLEX_KERNEL_ROWS};
    return table;
}

std::string available_kernel_names() {
    std::vector<std::string_view> names;
    for (const Kernel& k : kernel_table())
        if (k.available()) names.push_back(k.name);
    return fmt::format("{}", fmt::join(names, ", "));
}

const Kernel& select_kernel(std::string_view requested, std::string_view option) {
    std::string origin(option);
    if (requested.empty()) {
        const char* env = std::getenv("EWHFLEX_ARCH");
        if (env != nullptr && *env != '\0') {
            requested = env;
            origin = "EWHFLEX_ARCH";
        }
    }
    if (requested.empty() || requested == "best") {
        for (const Kernel& k : kernel_table())
            if (k.available()) return k;
    }
    for (const Kernel& k : kernel_table()) {
        if (k.name != requested) continue;
        if (!k.available())
            throw KernelChoiceError(origin, "kernel '" + std::string(requested) +
                                                "' is compiled in but this CPU or OS does not "
                                                "support it; available here: " +
                                                available_kernel_names());
        return k;
    }
    std::vector<std::string_view> known{"best"};
    for (const Kernel& k : kernel_table()) known.push_back(k.name);
    throw KernelChoiceError(origin,
                            "unknown kernel '" + std::string(requested) +
                                "'; expected one of: " + fmt::format("{}", fmt::join(known, ", ")));
}

}  // namespace ewhflex::kernels
