// Every file a run writes (the registry of output_tables.hpp), as (name, text) in the order
// they are written, and the one function that writes them into an output folder: the command
// line's `run`, each case of a sweep, the sweep's combined tables and the Python module's
// Result.write() all call write_run_files(), so every door goes through the same output guard,
// staging and manifest.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "output_dir.hpp"
#include "result_tables.hpp"

namespace ewhflex {

// A file's name and whole text: what write_folder_atomically() takes.
using RunFile = FolderFile;

std::vector<RunFile> run_files(const Scenario& s, const Inputs& in, const ModelRun& r,
                               const RunInfo& info);

// The files a run of `s` reads: the scenario file (when it has one) and every input table.
std::vector<std::filesystem::path> run_input_paths(const Scenario& s, const Inputs& in);

// Writes `files` into `out` and returns the names written, in order, manifest.json last.
// Refuses (InputError, nothing written) when a file of the folder is one of `inputs`
// (output_guard.hpp); otherwise stages every file and commits them with the manifest
// (output_dir.hpp), which records `fingerprint`.
std::vector<std::string> write_run_files(OutputDir& out, const std::vector<RunFile>& files,
                                         const std::vector<std::filesystem::path>& inputs,
                                         const std::string& fingerprint);
// The same for files streamed into `out`'s staging folder (OutputDir::open_staged), which are
// finished here: a sweep's combined tables, never held whole.
std::vector<std::string> write_run_files(OutputDir& out, std::vector<StagedFile>& files,
                                         const std::vector<std::filesystem::path>& inputs,
                                         const std::string& fingerprint);
// The same guard, then `folder` (a sweep's case folder) written whole in one durable commit
// (write_folder_atomically(): one fsync pass, one rename), replacing what it held.
std::vector<std::string> write_run_files(const std::filesystem::path& folder,
                                         const std::vector<RunFile>& files,
                                         const std::vector<std::filesystem::path>& inputs,
                                         const std::string& fingerprint);

}  // namespace ewhflex
