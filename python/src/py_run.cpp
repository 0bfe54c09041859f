#include "py_run.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <optional>

#include "cancel.hpp"
#include "input_error.hpp"
#include "inputs.hpp"
#include "interruptible.hpp"
#include "kernel_table.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "py_arguments.hpp"
#include "py_scenario.hpp"
#include "result_tables.hpp"
#include "run_files.hpp"
#include "scenario.hpp"
#include "sweep.hpp"

namespace ewhflex::python {
namespace py = pybind11;

namespace {

// What a run hands to Python: every file the CLI's `run` writes, in its order, as
// [(name, text)], the files it read (which Result.write() must not overwrite) and its
// fingerprint (what manifest.json records).
py::tuple run(const PyScenario& scenario, const py::object& threads, const py::object& arch,
              const py::object& progress) {
    const auto start = std::chrono::steady_clock::now();
    const int n = threads_argument(threads);
    const kernels::Kernel& kernel = kernel_argument(arch);
    const Scenario s = scenario.resolved();
    const Inputs in = load_inputs(s);
    std::vector<RunFile> files;
    run_interruptible(
        [&](const std::atomic<bool>& cancel, ProgressSink& sink) {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(n));
            Progress p{[&sink](int done, int total) { sink.report(done, total); }, &cancel, {}};
            const ModelRun r = run_model(s, in, kernel, p);
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const int running = std::min(n, tbb::info::default_concurrency());
            files = run_files(s, in, r, {running, n, std::string(kernel.name), wall});
        },
        progress);
    py::list out;
    for (const RunFile& f : files) out.append(py::make_tuple(f.name, py::bytes(f.text)));
    py::list inputs;
    for (const auto& path : run_input_paths(s, in)) inputs.append(path.string());
    return py::make_tuple(out, inputs, run_fingerprint(s, in));
}

// Runs a sweep file into `out_dir` (finished cases there are kept and skipped, as in the CLI).
// heaters= and seed= override every case as --heaters and --seed do, through the same path.
void sweep(const std::filesystem::path& file, const std::filesystem::path& out_dir,
           const py::object& heaters, const py::object& seed, const py::object& threads,
           const py::object& arch, const py::object& progress) {
    const int n = threads_argument(threads);
    const kernels::Kernel& kernel = kernel_argument(arch);
    std::vector<ScenarioOverride> every_case;
    if (!heaters.is_none())
        every_case.push_back(python_override("run.heaters", heaters, "heaters="));
    if (!seed.is_none()) every_case.push_back(python_override("run.seed", seed, "seed="));
    const Sweep definition = load_sweep(file, every_case);
    run_interruptible(
        [&](const std::atomic<bool>& cancel, ProgressSink& sink) {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(n));
            SweepProgress p;
            p.on_case_done = [&sink](const SweepCase&, bool, int done, int total) {
                sink.report(done, total);
            };
            p.cancel = &cancel;
            run_sweep(definition, out_dir, kernel, n, p);
        },
        progress);
}

// Result.write(): the files of a run into `dir` through the run writer the CLI uses.
std::vector<std::string> write_run(const std::filesystem::path& dir,
                                   const std::vector<std::pair<std::string, std::string>>& files,
                                   const std::vector<std::filesystem::path>& inputs,
                                   const std::string& fingerprint) {
    std::vector<RunFile> run;
    for (const auto& [name, text] : files) run.push_back({name, text});
    OutputDir out(dir);
    return write_run_files(out, run, inputs, fingerprint);
}

}  // namespace

void bind_run(py::module_& m) {
    m.def("run", &run, py::arg("scenario"), py::arg("threads"), py::arg("arch"),
          py::arg("progress"));
    m.def("sweep", &sweep, py::arg("file"), py::arg("out"), py::arg("heaters"), py::arg("seed"),
          py::arg("threads"), py::arg("arch"), py::arg("progress"));
    m.def("write_run", &write_run, py::arg("dir"), py::arg("files"), py::arg("inputs"),
          py::arg("fingerprint"),
          "Writes a run's (name, text) files into dir as the CLI does: refused if one would "
          "replace an input, staged, renamed together, manifest last; returns the names.");
}

}  // namespace ewhflex::python
