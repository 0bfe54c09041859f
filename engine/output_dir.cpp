#include "output_dir.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace ewhflex {

OutputDir::OutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec || !std::filesystem::is_directory(dir_))
        throw std::runtime_error("cannot create output folder " + dir_.string() + ": " +
                                 (ec ? ec.message() : "a file of that name exists"));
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
    for (const auto& [tmp, final_name] : staged_) std::filesystem::rename(tmp, final_name);
    staged_.clear();
}

}  // namespace ewhflex
