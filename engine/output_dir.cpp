#include "output_dir.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "input_error.hpp"

namespace ewhflex {

OutputDir::OutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {
    if (dir_.empty()) throw InputError("--out", 0, 0, "empty path; expected an output folder");
    std::error_code ec;
    if (std::filesystem::exists(dir_, ec) && !std::filesystem::is_directory(dir_, ec))
        throw InputError(dir_.string(), 0, 0,
                         "exists and is not a directory; expected an output folder (--out)");
    std::filesystem::create_directories(dir_, ec);
    if (ec || !std::filesystem::is_directory(dir_))
        throw InputError(dir_.string(), 0, 0,
                         "cannot create the output folder: " +
                             (ec ? ec.message() : std::string("unknown reason")));
}

OutputDir::~OutputDir() {
    std::error_code ec;
    for (const auto& [tmp, final_name] : staged_) std::filesystem::remove(tmp, ec);
}

void OutputDir::stage(const std::string& name, const std::string& content) {
    const std::filesystem::path final_name = dir_ / name;
    const std::filesystem::path tmp = dir_ / ("." + name + ".tmp-" + std::to_string(::getpid()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << content;
        out.flush();
        if (!out) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error("cannot write " + tmp.string());
        }
    }
    staged_.emplace_back(tmp, final_name);
}

void OutputDir::commit() {
    // Check every destination first, so that a destination that cannot be replaced (a folder
    // of that name) fails the run before any earlier result has been overwritten.
    for (const auto& [tmp, final_name] : staged_) {
        std::error_code ec;
        if (std::filesystem::exists(final_name, ec) &&
            !std::filesystem::is_regular_file(final_name, ec))
            throw InputError(
                final_name.string(), 0, 0,
                "is a folder or another non-regular file; the engine will not replace it "
                "(nothing was written)");
    }
    for (const auto& [tmp, final_name] : staged_) std::filesystem::rename(tmp, final_name);
    staged_.clear();
}

}  // namespace ewhflex
