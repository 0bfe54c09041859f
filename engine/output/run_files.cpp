#include "run_files.hpp"

#include "output_dir.hpp"
#include "output_guard.hpp"
#include "output_tables.hpp"
#include "scenario.hpp"

namespace ewhflex {

std::vector<RunFile> run_files(const Scenario& s, const Inputs& in, const ModelRun& r,
                               const RunInfo& info) {
    const TableContext context{s, in, r, info};
    std::vector<RunFile> files;
    for (const OutputTable* t : output_tables_for(s))
        files.push_back({std::string(t->name), table_text(*t, context)});
    return files;
}

std::vector<std::filesystem::path> run_input_paths(const Scenario& s, const Inputs& in) {
    std::vector<std::filesystem::path> inputs;
    if (!s.file.empty()) inputs.push_back(s.file);
    for (const auto& c : in.checksums) inputs.emplace_back(c.path);
    return inputs;
}

namespace {

// The guard every write of a run's files passes first: no file of `dir` is an input.
void refuse_overwriting_inputs(const std::filesystem::path& dir,
                               const std::vector<std::filesystem::path>& inputs) {
    refuse_outputs_that_are_inputs(run_output_paths(dir), inputs);
}

// The names of `files` in order, then manifest.json, which every commit writes last.
std::vector<std::string> names_written(const std::vector<RunFile>& files) {
    std::vector<std::string> names;
    for (const RunFile& f : files) names.push_back(f.name);
    names.emplace_back(MANIFEST_FILE);
    return names;
}

}  // namespace

std::vector<std::string> write_run_files(OutputDir& out, const std::vector<RunFile>& files,
                                         const std::vector<std::filesystem::path>& inputs,
                                         const std::string& fingerprint) {
    refuse_overwriting_inputs(out.path(), inputs);
    for (const RunFile& f : files) out.stage(f.name, f.text);
    out.commit(fingerprint);
    return names_written(files);
}

std::vector<std::string> write_run_files(OutputDir& out, std::vector<StagedFile>& files,
                                         const std::vector<std::filesystem::path>& inputs,
                                         const std::string& fingerprint) {
    refuse_overwriting_inputs(out.path(), inputs);
    std::vector<std::string> names;
    for (StagedFile& f : files) {
        out.stage(f);
        names.push_back(f.name());
    }
    out.commit(fingerprint);
    names.emplace_back(MANIFEST_FILE);
    return names;
}

std::vector<std::string> write_run_files(const std::filesystem::path& folder,
                                         const std::vector<RunFile>& files,
                                         const std::vector<std::filesystem::path>& inputs,
                                         const std::string& fingerprint) {
    refuse_overwriting_inputs(folder, inputs);
    write_folder_atomically(folder, files, fingerprint);
    return names_written(files);
}

}  // namespace ewhflex
