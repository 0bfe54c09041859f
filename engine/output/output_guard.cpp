#include "output_guard.hpp"

#include "input_error.hpp"
#include "output_dir.hpp"
#include "output_tables.hpp"

namespace ewhflex {

void refuse_outputs_that_are_inputs(const std::vector<std::filesystem::path>& outputs,
                                    const std::vector<std::filesystem::path>& inputs) {
    for (const auto& out : outputs) {
        std::error_code ec;
        if (!std::filesystem::exists(std::filesystem::symlink_status(out, ec))) continue;
        for (const auto& in : inputs) {
            // equivalent() compares device and inode after following links: a hard link or a
            // symbolic link to the input counts as the input.
            const bool same = std::filesystem::equivalent(out, in, ec) && !ec;
            const bool link_to = std::filesystem::is_symlink(out, ec) &&
                                 std::filesystem::weakly_canonical(out, ec) ==
                                     std::filesystem::weakly_canonical(in, ec);
            if (same || link_to)
                throw InputError(in.string(), 0, 0,
                                 "is an input of this run and would be overwritten by the output " +
                                     printable(out.string()) +
                                     "; expected an output folder (--out) that holds none of "
                                     "the run's inputs (nothing was written)");
        }
    }
}

void refuse_outputs_that_cannot_be_replaced(const std::vector<std::filesystem::path>& outputs) {
    for (const auto& out : outputs) {
        std::error_code ec;
        const auto status = std::filesystem::symlink_status(out, ec);
        if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
            throw InputError(
                out.string(), 0, 0,
                std::string(std::filesystem::is_directory(status) ? "is a folder"
                                                                  : "is not a regular file") +
                    " where an output goes; the engine will not replace it: "
                    "expected it removed or another --out (nothing was written)");
    }
}

std::vector<std::filesystem::path> run_output_paths(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> paths;
    for (const OutputTable& t : output_tables()) paths.push_back(dir / t.name);
    for (const std::string& name : OutputDir::own_names()) paths.push_back(dir / name);
    return paths;
}

}  // namespace ewhflex
