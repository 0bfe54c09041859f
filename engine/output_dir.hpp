// Writes a run's files so that a reader never sees a half-written result: every file is
// staged under a temporary name in the output folder and renamed into place only by
// commit(), after every file has been written. Files the engine does not own are untouched.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ewhflex {

class OutputDir {
  public:
    explicit OutputDir(std::filesystem::path dir);
    ~OutputDir();  // removes staged files that were not committed
    OutputDir(const OutputDir&) = delete;
    OutputDir& operator=(const OutputDir&) = delete;

    void stage(const std::string& name, const std::string& content);
    void commit();  // renames every staged file to its final name
    const std::filesystem::path& path() const { return dir_; }

  private:
    std::filesystem::path dir_;
    std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // tmp, final
};

}  // namespace ewhflex
