// Refuses, before anything is simulated, an output folder in which writing the outputs would
// replace one of the run's own input files (by name, hard link or symbolic link), or where an
// output's name is taken by something the engine will not replace (a folder, a FIFO).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ewhflex {

// Throws InputError naming the input when one of `outputs` (paths the run will write or
// remove) is the same file as one of `inputs`.
void refuse_outputs_that_are_inputs(const std::vector<std::filesystem::path>& outputs,
                                    const std::vector<std::filesystem::path>& inputs);

// Throws InputError naming the first of `outputs` that exists and is not a regular file, so
// that the run stops before its simulation instead of at its commit.
void refuse_outputs_that_cannot_be_replaced(const std::vector<std::filesystem::path>& outputs);

// What one run writes into `dir`: every output table, the manifest and the lock file.
std::vector<std::filesystem::path> run_output_paths(const std::filesystem::path& dir);

}  // namespace ewhflex
