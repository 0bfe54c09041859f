#include "sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "cluster.hpp"
#include "csv_write.hpp"
#include "file_access.hpp"
#include "input_error.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "output_guard.hpp"
#include "output_tables.hpp"
#include "result_tables.hpp"
#include "run_errors.hpp"
#include "run_files.hpp"
#include "scenario_override.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"
#include "sha256.hpp"
#include "suggest.hpp"
#include "sweep_schedule.hpp"

namespace ewhflex {
namespace {

// Where in the sweep file a parameter was set ([set] or an axis), for messages.
struct SweepSource {
    int line = 0, column = 0;
};

// A value as a label: shortest round-trip numbers (fmt's {}), arrays joined with ';'.
std::string label(const nlohmann::json& value) {
    if (value.is_array()) {
        std::string s;
        for (const auto& e : value) {
            if (!s.empty()) s += ';';
            s += label(e);
        }
        return s;
    }
    if (value.is_string()) return value.get<std::string>();
    if (value.is_number_float()) return fmt::format("{}", value.get<double>());
    if (value.is_number_integer()) return fmt::format("{}", value.get<std::int64_t>());
    return value.dump();
}

std::string display(const toml::node& value) {
    if (const toml::array* a = value.as_array()) {
        std::string s;
        for (const toml::node& e : *a) {
            if (!s.empty()) s += ';';
            s += display(e);
        }
        return s;
    }
    if (value.is_string()) return *value.value<std::string>();
    if (value.is_floating_point()) return fmt::format("{}", *value.value<double>());
    if (value.is_integer()) return fmt::format("{}", *value.value<std::int64_t>());
    if (value.is_boolean()) return *value.value<bool>() ? "true" : "false";
    return "?";
}

// The label of `dotted` in the resolved parameters (resolved_parameters_json: the value that
// runs).
std::string resolved_label(const nlohmann::json& resolved, const std::string& dotted,
                           const std::string& as_written) {
    const auto dot = dotted.find('.');
    const std::string table = dotted.substr(0, dot), key = dotted.substr(dot + 1);
    if (table == "data") return as_written;  // the file as the sweep names it
    if (!resolved.contains(table) || !resolved[table].contains(key)) return as_written;
    return label(resolved[table][key]);
}

std::string case_folder(int index) {
    return fmt::format("{:04d}", index);
}

}  // namespace

// Product of the axis lengths, or an InputError when it exceeds MAX_SWEEP_CASES (checked at
// every step, so it cannot wrap around).
std::size_t count_cases(const std::vector<std::size_t>& lengths, const std::string& file) {
    std::uint64_t total = 1;
    for (const std::size_t n : lengths) {
        if (__builtin_mul_overflow(total, std::uint64_t(n), &total) || total > MAX_SWEEP_CASES) {
            const std::string product = fmt::format("{}", fmt::join(lengths, " x "));
            throw InputError(file, 0, 0,
                             fmt::format("the axes make {} cases, more than the limit of {}; "
                                         "expected fewer or shorter axes (or several sweeps)",
                                         product, MAX_SWEEP_CASES));
        }
    }
    return std::size_t(total);
}

std::string case_values(const Sweep& sweep, const SweepCase& c) {
    std::vector<std::string> pairs;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a)
        pairs.push_back(sweep.axes[a] + " = " + c.values[a]);
    return fmt::format("{}", fmt::join(pairs, ", "));
}

// What builds any case of the sweep: its size grows with the axes, not with the cases.
struct Sweep::Plan {
    using InputsOf = std::function<std::shared_ptr<const Inputs>(const Scenario&)>;
    struct Axis {
        std::string dotted, table, key;
        std::vector<std::shared_ptr<const toml::node>> values;
        std::vector<std::string> display;  // as written in the sweep file
        std::vector<SweepSource> at;
    };

    std::string name;           // the sweep file, for messages
    std::filesystem::path dir;  // its folder: [data] paths are relative to it
    std::filesystem::path base_path;
    // Each case parses the base's text again rather than copying one table: a copy has no
    // source positions, and an error in the base must name its line and column.
    std::string base_text;
    std::vector<ScenarioOverride> set;
    std::map<std::string, SweepSource> set_at;
    std::vector<Axis> axes;
    // The overrides of every case from the door that runs the sweep (--heaters, heaters=),
    // assigned after [set] and the axes.
    std::vector<ScenarioOverride> every_case;
    // The inputs of every case by inputs_key(), read while load_sweep() builds the cases and
    // only looked up afterwards: a case built later reads no file.
    std::map<std::string, std::shared_ptr<const Inputs>> inputs;

    // `scenario = "BASE.toml"`: the base scenario, resolved against the sweep's folder, its
    // text read and parsed once so that a syntax error stops the sweep here.
    void read_base(const toml::table& root) {
        const auto base_name = root["scenario"].value<std::string>();
        if (!base_name)
            throw InputError(name, 0, 0,
                             "expected scenario = \"BASE.toml\" (the base scenario file)");
        base_path = (dir / *base_name).lexically_normal();
        if (auto problem = regular_file_problem(base_path)) {
            const auto& at = root["scenario"].node()->source().begin;
            throw InputError(name, int(at.line), int(at.column),
                             "scenario = " + quote_value(*base_name) + ": " +
                                 (*problem == "not found" ? "file not found" : *problem) +
                                 " (resolved to " + printable(base_path.string()) + ")");
        }
        base_text = read_file(base_path);
        parse_toml_text(base_text, base_path);
    }

    // [set]: overrides of every case, each named at its line in the sweep file.
    void read_set(const toml::table& root) {
        const toml::table* table = root["set"].as_table();
        if (!table) return;
        for (const auto& [key, value] : *table) {
            const auto [t, k] = split_override_key(std::string(key.str()), value, name);
            const SweepSource at{int(value.source().begin.line), int(value.source().begin.column)};
            set.push_back({t, k, resolve_override(t, value, dir), {name, at.line}});
            set_at[t + "." + k] = at;
        }
    }

    // [axes]: their names and lengths, then (once the case count is known to be within the
    // limit) their values. Returns the number of cases.
    std::size_t read_axes(const toml::table& root) {
        const toml::table* table = root["axes"].as_table();
        if (!table) return 1;
        std::vector<std::size_t> lengths;
        std::vector<const toml::array*> values;
        for (const auto& [key, value] : *table) {
            Axis axis;
            axis.dotted = std::string(key.str());
            std::tie(axis.table, axis.key) = split_override_key(axis.dotted, value, name);
            values.push_back(value.as_array());
            if (!values.back() || values.back()->empty())
                throw InputError(
                    name, int(value.source().begin.line), int(value.source().begin.column),
                    "axis " + quote_value(axis.dotted) + " must be a non-empty array of values");
            lengths.push_back(values.back()->size());
            axes.push_back(std::move(axis));
        }
        const std::size_t cases = count_cases(lengths, name);  // before any value is resolved
        for (std::size_t a = 0; a < axes.size(); ++a)
            for (const toml::node& v : *values[a]) {
                axes[a].values.push_back(resolve_override(axes[a].table, v, dir));
                axes[a].display.push_back(display(v));
                axes[a].at.push_back({int(v.source().begin.line), int(v.source().begin.column)});
            }
        return cases;
    }

    // Case `index`, its inputs from `inputs_of`; an InputError names the case.
    SweepCase build(std::size_t index, const InputsOf& inputs_of) const {
        std::vector<std::size_t> pick(axes.size());
        for (std::size_t a = axes.size(), rest = index; a-- > 0;) {
            pick[a] = rest % axes[a].values.size();
            rest /= axes[a].values.size();
        }
        std::vector<ScenarioOverride> overrides = set;
        for (std::size_t a = 0; a < axes.size(); ++a)
            overrides.push_back({axes[a].table,
                                 axes[a].key,
                                 axes[a].values[pick[a]],
                                 {name, axes[a].at[pick[a]].line}});
        overrides.insert(overrides.end(), every_case.begin(), every_case.end());
        SweepCase c{int(index), {}, {}, {}, {}};
        try {
            c.scenario = scenario_with_overrides(parse_toml_text(base_text, base_path), base_path,
                                                 overrides);
            c.inputs = inputs_of(c.scenario);
            check_inputs(c.scenario, *c.inputs);
        } catch (const InputError& e) {
            throw in_case(e, index, pick);
        }
        const auto resolved = nlohmann::json::parse(resolved_parameters_json(c.scenario));
        for (std::size_t a = 0; a < axes.size(); ++a)
            c.values.push_back(resolved_label(resolved, axes[a].dotted, axes[a].display[pick[a]]));
        c.fingerprint = run_fingerprint(c.scenario, *c.inputs);
        return c;
    }

    // A value the sweep file set is reported at its line and column there, with the case; one
    // given for every case by the door that runs the sweep as it is (it is wrong in every
    // case); anything else where it is (the base scenario, a data file), with the case named.
    InputError in_case(const InputError& e, std::size_t index,
                       const std::vector<std::size_t>& pick) const {
        for (const ScenarioOverride& o : every_case)
            if (e.file() == o.at.where && e.key() == o.table + "." + o.key) return e;
        std::map<std::string, SweepSource> where = set_at;
        std::vector<std::string> which;  // "key = value" of each axis
        for (std::size_t a = 0; a < axes.size(); ++a) {
            where[axes[a].dotted] = axes[a].at[pick[a]];
            which.push_back(axes[a].dotted + " = " + printable(axes[a].display[pick[a]]));
        }
        const std::string context = fmt::format("case {} ({})", index, fmt::join(which, ", "));
        if (const auto it = where.find(e.key()); it != where.end() && e.file() == name)
            return InputError(name, it->second.line, it->second.column,
                              context + ": " + e.message(), e.key());
        return InputError(e.file(), e.line(), e.column(),
                          e.message() + " (in " + context + " of " + name + ")", e.key());
    }
};

SweepCase Sweep::build(std::size_t index) const {
    return plan_->build(index, [this](const Scenario& s) {
        const auto it = plan_->inputs.find(inputs_key(s));
        if (it == plan_->inputs.end())
            throw std::logic_error("sweep case built with data files that load_sweep did not read");
        return it->second;
    });
}

namespace {

// The sweep file's table, refused when it is no readable file or holds other keys than
// scenario, [set] and [axes].
toml::table read_sweep_file(const std::filesystem::path& file) {
    const std::string name = file.string();
    if (auto problem = regular_file_problem(file))
        throw InputError(name, 0, 0, *problem == "not found" ? "sweep file not found" : *problem);
    toml::table root = parse_toml_file(file);
    for (const auto& [key, node] : root) {
        const std::string k(key.str());
        if (k != "scenario" && k != "set" && k != "axes")
            throw InputError(name, int(node.source().begin.line), int(node.source().begin.column),
                             "unknown key " + quote_value(k) +
                                 did_you_mean(k, {"scenario", "set", "axes"}) +
                                 "; expected scenario = \"BASE.toml\", [set] and [axes]");
    }
    return root;
}

}  // namespace

Sweep load_sweep(const std::filesystem::path& file, const std::vector<ScenarioOverride>& every_case,
                 const std::function<void(const SweepCase&)>& checked) {
    const toml::table root = read_sweep_file(file);
    auto plan = std::make_shared<Sweep::Plan>();
    plan->name = file.string();
    plan->dir = file.parent_path().empty() ? "." : file.parent_path();
    plan->every_case = every_case;
    plan->read_base(root);
    plan->read_set(root);
    Sweep sweep;
    sweep.file = file;
    sweep.inputs = {file, plan->base_path};
    sweep.cases_ = plan->read_axes(root);
    for (const Sweep::Plan::Axis& axis : plan->axes) sweep.axes.push_back(axis.dotted);

    // Every case is built once here, so that a bad one is refused before anything runs, and
    // dropped: what is kept of it is its part of the definition's hash and of the estimates.
    Sha256 definition;
    definition.update(fmt::format("axes={}\n", fmt::join(sweep.axes, ";")));
    const auto read_once = [&plan](const Scenario& s) {
        auto& shared = plan->inputs[inputs_key(s)];
        if (!shared) shared = std::make_shared<const Inputs>(read_inputs(s));
        return shared;
    };
    for (std::size_t index = 0; index < sweep.cases_; ++index) {
        const SweepCase c = plan->build(index, read_once);
        for (const auto& checksum : c.inputs->checksums)
            if (std::find(sweep.inputs.begin(), sweep.inputs.end(), checksum.path) ==
                sweep.inputs.end())
                sweep.inputs.emplace_back(checksum.path);
        definition.update(c.fingerprint + "\n");
        sweep.estimated_output_bytes += 2 * estimated_output_bytes(c.scenario, *c.inputs);
        if (checked) checked(c);
    }
    sweep.plan_ = std::move(plan);
    sweep.definition_sha256 = definition.hex();
    return sweep;
}

namespace {

// The guards of output_guard.hpp over the sweep's own files, then over each case folder's
// (one folder's paths at a time: those of 10^4 folders at once would be most of the memory).
void refuse_bad_outputs(const Sweep& sweep, const std::filesystem::path& out_dir) {
    std::vector<std::filesystem::path> own = run_output_paths(out_dir);
    for (const char* name : {"cases.csv", "sweep.json"}) own.push_back(out_dir / name);
    const auto case_paths = [&](std::size_t index) {
        return run_output_paths(out_dir / "cases" / case_folder(int(index)));
    };
    refuse_outputs_that_are_inputs(own, sweep.inputs);
    for (std::size_t i = 0; i < sweep.size(); ++i)
        refuse_outputs_that_are_inputs(case_paths(i), sweep.inputs);
    refuse_outputs_that_cannot_be_replaced(own);
    for (std::size_t i = 0; i < sweep.size(); ++i)
        refuse_outputs_that_cannot_be_replaced(case_paths(i));
}

// A case folder is replaced whole when its case runs, so no input may lie in one.
void refuse_inputs_in_case_folders(const Sweep& sweep, const std::filesystem::path& out_dir) {
    std::error_code ec;
    const std::filesystem::path cases = std::filesystem::weakly_canonical(out_dir / "cases", ec);
    for (const auto& input : sweep.inputs) {
        const auto in = std::filesystem::weakly_canonical(input, ec).lexically_relative(cases);
        if (!ec && !in.empty() && *in.begin() != ".." && *in.begin() != ".")
            throw InputError(input.string(), 0, 0,
                             "is an input of this sweep and lies in its case folders (" +
                                 printable((out_dir / "cases").string()) +
                                 "), which the sweep replaces; expected an output folder (--out) "
                                 "that holds none of the sweep's inputs (nothing was written)");
    }
}

// Locks the sweep's folder for the life of `owned`, refuses results of another definition
// and writes sweep.json.
void own_sweep_folder(const Sweep& sweep, const std::filesystem::path& out_dir,
                      std::optional<OutputDir>& owned) {
    owned.emplace(out_dir);  // locked until the sweep ends
    const std::filesystem::path definition_file = out_dir / "sweep.json";
    nlohmann::ordered_json definition;
    definition["sweep"] = sweep.file.string();
    definition["definition_sha256"] = sweep.definition_sha256;
    definition["axes"] = sweep.axes;
    definition["cases"] = sweep.size();
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(definition_file, ec))) {
        const auto previous = nlohmann::json::parse(read_file(definition_file), nullptr, false);
        if (previous.is_discarded() ||
            previous.value("definition_sha256", "") != sweep.definition_sha256)
            throw InputError(out_dir.string(), 0, 0,
                             "holds results of a different sweep definition (sweep.json "
                             "differs: parameters, data or overrides changed); refusing to mix "
                             "old and new results: use another --out folder or remove this one");
    }
    owned->stage("sweep.json",
                 definition.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    owned->commit(sweep.definition_sha256);
}

// Runs one case and writes its folder in one durable commit (write_run_files).
void run_case(const Sweep& sweep, const SweepCase& c, const std::filesystem::path& out_dir,
              const kernels::Kernel& kernel, int threads, const SweepProgress& progress,
              SimulationCache& cache) {
    const auto start = std::chrono::steady_clock::now();
    Progress simulations;
    simulations.cancel = progress.cancel;
    if (progress.on_simulation_done)
        simulations.on_simulation_done = [&](int finished, int simulations_total) {
            progress.on_simulation_done(c, finished, simulations_total);
        };
    const ModelRun r = run_model(c.scenario, *c.inputs, kernel, simulations, &cache);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_run_files(
        out_dir / "cases" / case_folder(c.index),
        run_files(c.scenario, *c.inputs, r, {threads, threads, std::string(kernel.name), wall}),
        sweep.inputs, c.fingerprint);
}

// The text of a case's table without its header line.
std::string_view rows_of(const std::string& table_text) {
    const auto end_of_header = table_text.find('\n');
    return end_of_header == std::string::npos
               ? std::string_view()
               : std::string_view(table_text).substr(end_of_header + 1);
}

// Appends the rows of a case's table with the case and swept values in front.
void append_rows(StagedFile& out, std::string_view rows, const std::string& prefix) {
    while (!rows.empty()) {
        const auto end = rows.find('\n');
        const std::string_view line = rows.substr(0, end);
        out.append(prefix);
        out.append(line);
        out.append("\n");
        rows.remove_prefix(end == std::string_view::npos ? rows.size() : end + 1);
    }
}

// Rank 0: cases.csv and the combined tables, streamed from the case folders in case order
// (one folder in memory at a time): the same bytes whether the cases ran in this invocation
// or an earlier one, and memory that does not grow with the case count. The names written,
// manifest.json last.
std::vector<std::string> write_combined_tables(const Sweep& sweep, OutputDir& top) {
    std::string columns = "case";
    for (const std::string& axis : sweep.axes) (columns += ',') += csv_cell(axis);
    // Every case writes the same tables: [activation]'s presence is not a sweep axis.
    std::vector<const OutputTable*> tables;
    if (sweep.size() > 0)
        for (const OutputTable* t : output_tables_for(sweep.build(0).scenario))
            if (t->combined) tables.push_back(t);
    std::vector<StagedFile> written;  // cases.csv, then the combined tables
    written.reserve(tables.size() + 1);
    written.emplace_back(top.open_staged("cases.csv"));
    written.front().append(columns + "\n");
    for (const OutputTable* t : tables) {
        written.emplace_back(top.open_staged(std::string(t->name)));
        written.back().append(columns + "," + table_header(*t) + "\n");
    }
    for (std::size_t index = 0; index < sweep.size(); ++index) {
        const SweepCase c = sweep.build(index);
        std::string prefix = std::to_string(c.index);
        for (const std::string& v : c.values) (prefix += ',') += csv_cell(v);
        written.front().append(prefix + "\n");
        const std::filesystem::path folder = top.path() / "cases" / case_folder(c.index);
        std::vector<FolderFile> files;
        try {
            files = read_committed_folder(folder, c.fingerprint);
        } catch (const std::runtime_error& e) {
            throw std::runtime_error("case folder changed during the sweep: " +
                                     std::string(e.what()));
        }
        for (std::size_t t = 0; t < tables.size(); ++t) {
            const auto file = std::find_if(files.begin(), files.end(), [&](const FolderFile& f) {
                return f.name == tables[t]->name;
            });
            if (file == files.end())
                throw std::runtime_error("case folder " + folder.string() + " has no " +
                                         std::string(tables[t]->name));
            append_rows(written[t + 1], rows_of(file->text), prefix + ",");
        }
    }
    return write_run_files(top, written, sweep.inputs, sweep.definition_sha256);
}

// The case last built for the schedule, handed on rather than built again: to_run() builds
// it, run() and on_done() take it when it is theirs (under mpirun another case may have taken
// the place, and they build it anew). One case, whatever the case count.
class LastCase {
  public:
    explicit LastCase(const Sweep& sweep) : sweep_(sweep) {}
    void keep(SweepCase c) {
        std::lock_guard lock(mutex_);
        last_ = std::move(c);
    }
    SweepCase take(int index) {
        {
            std::lock_guard lock(mutex_);
            if (last_ && last_->index == index) {
                SweepCase c = std::move(*last_);
                last_.reset();
                return c;
            }
        }
        return sweep_.build(std::size_t(index));
    }

  private:
    const Sweep& sweep_;
    std::mutex mutex_;
    std::optional<SweepCase> last_;
};

// Under mpirun rank 0 alone owns the sweep's folder; every rank writes the cases it runs. The
// checks of the folder are agreed by every rank: a refused folder is one message.
void prepare_sweep_folder(const Sweep& sweep, const std::filesystem::path& out_dir,
                          std::optional<OutputDir>& owned) {
    run_checked_on_every_rank([&] {
        refuse_bad_outputs(sweep, out_dir);
        refuse_inputs_in_case_folders(sweep, out_dir);
        if (cluster::is_root()) {
            own_sweep_folder(sweep, out_dir, owned);
            remove_leftovers(out_dir / "cases");  // staging folders of dead processes
        }
    });
}

// What a rank does with the cases the schedule hands it (sweep_schedule.hpp): find out
// whether one is to run, run it, and (rank 0) report each case of every rank, one at a time,
// whichever of its threads finds or finishes them.
class CaseRunner {
  public:
    CaseRunner(const Sweep& sweep, const std::filesystem::path& out_dir,
               const kernels::Kernel& kernel, int threads, const SweepProgress& progress)
        : sweep_(sweep),
          out_dir_(out_dir),
          kernel_(kernel),
          threads_(threads),
          progress_(progress),
          last_(sweep) {}

    // A case whose folder holds its finished, matching results is reported as skipped.
    bool to_run(int index) {
        SweepCase c = sweep_.build(std::size_t(index));
        if (OutputDir::incomplete(out_dir_ / "cases" / case_folder(index), c.fingerprint)) {
            last_.keep(std::move(c));
            return true;
        }
        report(c, true);
        return false;
    }
    void run(int index) {
        SweepCase c = last_.take(index);
        run_case(sweep_, c, out_dir_, kernel_, threads_, progress_, cache_);
        last_.keep(std::move(c));
    }
    void done(int index) {
        if (progress_.on_case_done) report(last_.take(index), false);
    }

  private:
    void report(const SweepCase& c, bool skipped) {
        if (!progress_.on_case_done) return;
        std::lock_guard lock(reporting_);
        progress_.on_case_done(c, skipped, ++done_, int(sweep_.size()));
    }

    const Sweep& sweep_;
    const std::filesystem::path& out_dir_;
    const kernels::Kernel& kernel_;
    int threads_;
    const SweepProgress& progress_;
    SimulationCache cache_;  // the simulations shared between the cases this rank runs
    LastCase last_;
    std::mutex reporting_;
    int done_ = 0;
};

}  // namespace

std::vector<std::string> run_sweep(const Sweep& sweep, const std::filesystem::path& out_dir,
                                   const kernels::Kernel& kernel, int threads,
                                   const SweepProgress& progress) {
    std::optional<OutputDir> owned;
    prepare_sweep_folder(sweep, out_dir, owned);
    CaseRunner runner(sweep, out_dir, kernel, threads, progress);
    CaseWork work;
    work.cases = int(sweep.size());
    work.stop = progress.cancel;
    work.to_run = [&runner](int index) { return runner.to_run(index); };
    work.run = [&runner](int index) { runner.run(index); };
    work.on_done = [&runner](int index, int) { runner.done(index); };
    run_cases(work);
    if (!owned) return {};
    std::vector<std::string> written{"sweep.json"};  // committed before the cases ran
    const auto names = write_combined_tables(sweep, *owned);
    written.insert(written.end(), names.begin(), names.end());
    return written;
}

}  // namespace ewhflex
