// Refuses, before anything is simulated, an output folder in which writing the outputs would
// replace one of the run's own input files (by name, hard link or symbolic link).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ewhflex {

// Throws InputError naming the input when one of `outputs` (paths the run will write or
// remove) is the same file as one of `inputs`.
void refuse_outputs_that_are_inputs(const std::vector<std::filesystem::path>& outputs,
                                    const std::vector<std::filesystem::path>& inputs);

// What one run writes into `dir`: every output table, the manifest and the lock file.
std::vector<std::filesystem::path> run_output_paths(const std::filesystem::path& dir);

}  // namespace ewhflex
