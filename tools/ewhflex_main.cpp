// The ewhflex command line: run the method on a scenario, or describe the build and machine.
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <tuple>

#include "battery_export.hpp"
#include "cancel.hpp"
#include "cli_support.hpp"
#include "cluster.hpp"
#include "data_location.hpp"
#include "input_error.hpp"
#include "inputs.hpp"
#include "kernel_table.hpp"
#include "memory_estimate.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "output_guard.hpp"
#include "output_tables.hpp"
#include "plotter.hpp"
#include "result_tables.hpp"
#include "run_errors.hpp"
#include "run_files.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "scenario_override.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"
#include "stop_signals.hpp"
#include "sweep.hpp"
#include "thread_limits.hpp"

namespace {

using namespace ewhflex;

struct RunOptions {
    std::string scenario;
    std::string areas;
    std::string months;
    std::string heaters, seed;  // read as the scenario keys they override
    std::string threads;        // parsed by whole_option(), for its messages
    std::string arch;
    std::string out;
    std::string data_dir;
    bool quiet = false;
    bool no_plots = false;
};

// The options that set scenario parameters, as overrides of their keys: the reader's checks
// and messages (scenario_override.hpp), with the option named as the value's place.
std::vector<ScenarioOverride> scenario_options(const RunOptions& o) {
    std::vector<ScenarioOverride> overrides;
    for (const auto& [option, text, key] : {std::tuple{"--areas", &o.areas, "run.areas"},
                                            std::tuple{"--months", &o.months, "run.months"},
                                            std::tuple{"--heaters", &o.heaters, "run.heaters"},
                                            std::tuple{"--seed", &o.seed, "run.seed"}}) {
        if (text->empty()) continue;  // not given (an empty value is refused by CLI11's pass)
        const ScenarioParam& p = *find_scenario_param(key);
        overrides.push_back({p.table, p.key, override_from_text(p, *text, option), {option, 0}});
    }
    return overrides;
}

// The worker threads asked for and those that can run: TBB's arena never has more workers
// than the machine's concurrency, whatever global_control allows.
struct Threads {
    int requested;
    int running;
};

Threads thread_counts(const RunOptions& o) {
    const int machine = tbb::info::default_concurrency();
    const int requested =
        int(whole_option("--threads", o.threads, MIN_THREADS, MAX_THREADS).value_or(machine));
    return {requested, std::min(requested, machine)};
}

std::string megabytes(std::uint64_t bytes) {
    return bytes < (1u << 20) ? "under 1 MB" : fmt::format("about {:.0f} MB", double(bytes) / 1e6);
}

// Progress on stderr: an updating line on a terminal, a line per tenth otherwise.
class ProgressPrinter {
  public:
    ProgressPrinter(bool quiet, const char* what)
        : quiet_(quiet), tty_(::isatty(STDERR_FILENO)), what_(what) {}
    void operator()(int done, int total) {
        if (quiet_) return;
        std::lock_guard lock(mutex_);
        const double elapsed = seconds_since(start_);
        const double remaining = elapsed / done * (total - done);
        if (tty_) {
            std::fprintf(stderr, "\r%s %d/%d, %.1f s elapsed, ~%.0f s left   ", what_, done, total,
                         elapsed, remaining);
            if (done == total) std::fputc('\n', stderr);
        } else if (done * 10 / total != (done - 1) * 10 / total || done == total) {
            std::fprintf(stderr, "%s %d/%d, %.1f s elapsed, ~%.0f s left\n", what_, done, total,
                         elapsed, remaining);
        }
    }
    static double seconds_since(std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }

  private:
    bool quiet_, tty_;
    const char* what_;  // what is counted: "simulations", "dispatches"
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Started before the simulation (see FigureDrawer); left empty with --no-plots.
void start_figures(const RunOptions& o, const std::filesystem::path& dir,
                   std::optional<FigureDrawer>& figures, std::vector<std::string> options = {}) {
    if (o.no_plots) return;
    const Location plotter = plotter_script();
    figures.emplace(plotter.path, plotter.found_by, dir, o.quiet, std::move(options));
}

// One case runs at a time, and the sweep's cache keeps every case's simulations: gathered
// case by case while load_sweep() checks them, since the sweep keeps no case.
class SweepMemoryEstimate {
  public:
    explicit SweepMemoryEstimate(int threads) : threads_(threads) {}
    void add(const SweepCase& c) {
        MemoryEstimate e = run_memory_estimate(c.scenario, *c.inputs, threads_);
        if (largest_.parts.empty() || e.total() > largest_.total()) largest_ = std::move(e);
        cached_ += double(estimated_cached_bytes(c.scenario, *c.inputs));
        ++cases_;
    }
    MemoryEstimate estimate() const {
        MemoryEstimate e = largest_;
        e.parts.push_back({fmt::format("the cached simulations of {} cases", cases_),
                           "fewer cases (shorter axes)", cached_});
        return e;
    }

  private:
    int threads_;
    MemoryEstimate largest_;
    double cached_ = 0.0;
    std::size_t cases_ = 0;
};

// Figures that could not be drawn are the run's error (exit 2 when the user can fix it, e.g.
// no matplotlib, else 1); the tables are complete and say so.
int figures_failed(const FigureFailure& failure, const std::filesystem::path& dir) {
    std::fprintf(stderr,
                 "ewhflex: error: figures not drawn into %s: %s; the tables are complete "
                 "(--no-plots skips the figures)\n",
                 (dir / "figures").c_str(), failure.problem.c_str());
    return failure.environment ? EXIT_BAD_INPUT : EXIT_INTERNAL;
}

// What figures need of --out, checked before the simulation: a figures folder it can write.
void check_figures_folder(const RunOptions& o) {
    if (!o.no_plots) refuse_unwritable_figures_folder(o.out);
}

int command_run(const RunOptions& o, const std::atomic<bool>* stop) {
    const auto start = std::chrono::steady_clock::now();
    Scenario s;
    Inputs in;
    const kernels::Kernel* kernel = nullptr;
    Threads threads{1, 1};
    std::optional<tbb::global_control> limit;
    std::optional<OutputDir> written;  // rank 0 alone writes
    std::optional<FigureDrawer> figures;
    std::vector<std::filesystem::path> inputs;  // the run's input files, never overwritten
    // Every check of the inputs, the output folder and the machine comes before hours of
    // simulation; under mpirun every rank makes them and the ranks agree on the outcome.
    run_checked_on_every_rank([&] {
        set_data_dir_option(o.data_dir);
        const std::filesystem::path scenario_path =
            o.scenario.empty() ? default_scenario_path() : std::filesystem::path(o.scenario);
        s = scenario_with_overrides(parse_scenario_file(scenario_path), scenario_path,
                                    scenario_options(o));
        kernel = &kernels::select_kernel(o.arch);
        in = load_inputs(s);
        threads = thread_counts(o);
        limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads.requested));
        inputs = run_input_paths(s, in);
        const auto outputs = run_output_paths(o.out);
        refuse_outputs_that_are_inputs(outputs, inputs);
        refuse_outputs_that_cannot_be_replaced(outputs);
        check_figures_folder(o);
        check_memory(run_memory_estimate(s, in, threads.running), s.file.string(), "this run");
        if (cluster::is_root()) {
            written.emplace(o.out);
            start_figures(o, written->path(), figures);
        }
    });
    // Under mpirun every rank simulates its part; rank 0 alone reports and writes.
    const int ranks = cluster::size();
    const bool quiet = o.quiet || !cluster::is_root();
    if (!quiet)
        std::fprintf(stderr,
                     "ewhflex: %zu areas x %zu months, N = %ld heaters, kernel %s, %d threads%s, "
                     "%s of output\n",
                     s.run().areas.size(), s.run().months.size(), s.run().heaters,
                     std::string(kernel->name).c_str(), threads.running,
                     ranks > 1 ? (" per rank, " + std::to_string(ranks) + " ranks").c_str() : "",
                     megabytes(estimated_output_bytes(s, in)).c_str());
    ProgressPrinter printer(quiet, "simulations");
    std::optional<ProgressPrinter> dispatches;  // started with the first dispatch
    Progress progress{[&printer](int done, int total) { printer(done, total); }, stop,
                      [&](int done, int total) {
                          if (!dispatches) dispatches.emplace(quiet, "dispatches");
                          (*dispatches)(done, total);
                      }};
    const ModelRun r = run_model(s, in, *kernel, progress, nullptr, Spread::all_ranks);
    throw_if_cancelled(stop);  // a stop during the last block: nothing is written
    const double wall = ProgressPrinter::seconds_since(start);
    if (!written) return 0;
    OutputDir& out = *written;

    const std::vector<std::string> names = write_run_files(
        out,
        run_files(s, in, r,
                  {threads.running, threads.requested, std::string(kernel->name), wall, ranks}),
        inputs, run_fingerprint(s, in));
    // The simulation's threads are free again: the figures are drawn on them.
    const auto failure = figures ? figures->draw(threads.running) : std::nullopt;
    if (!o.quiet) {
        std::cout << run_summary(s, r);
        std::cout << "wrote " << fmt::format("{}", fmt::join(names, ", ")) << " into "
                  << out.path().string() << " in " << wall << " s\n";
    }
    return failure ? figures_failed(*failure, out.path()) : 0;
}

// What a sweep needs before its first case: the sweep loaded and every case checked, the
// kernel, the threads, the memory and the figures' folder; under mpirun every rank checks and
// the ranks agree on the outcome.
struct SweepSetUp {
    std::optional<Sweep> sweep;
    const kernels::Kernel* kernel = nullptr;
    Threads threads{1, 1};
    std::optional<tbb::global_control> limit;
    std::optional<FigureDrawer> figures;
};

void set_up_sweep(const RunOptions& o, SweepSetUp& up) {
    run_checked_on_every_rank([&] {
        set_data_dir_option(o.data_dir);
        up.kernel = &kernels::select_kernel(o.arch);
        up.threads = thread_counts(o);
        SweepMemoryEstimate memory(up.threads.running);
        up.sweep = load_sweep(o.scenario, scenario_options(o),
                              [&memory](const SweepCase& c) { memory.add(c); });
        up.limit.emplace(tbb::global_control::max_allowed_parallelism,
                         std::size_t(up.threads.requested));
        check_memory(memory.estimate(), up.sweep->file.string(), "this sweep");
        check_figures_folder(o);
        // Sweep-level figures only (per-case figures on demand: tools/plot.py OUT --per-case),
        // drawn by rank 0.
        if (cluster::is_root()) start_figures(o, o.out, up.figures, {"--no-per-case"});
    });
}

// The sweep's progress on stderr (rank 0 alone reports): on a terminal one updating line
// (cases, and simulations within the running case), otherwise a plain line per case.
class SweepReporter {
  public:
    // `start`: when the command started (elapsed times count the loading too).
    SweepReporter(const Sweep& sweep, bool quiet, std::chrono::steady_clock::time_point start)
        : sweep_(sweep), quiet_(quiet), start_(start) {}

    SweepProgress progress(const std::atomic<bool>* stop) {
        SweepProgress p;
        p.on_case_done = [this](const SweepCase& c, bool skipped, int done, int total) {
            case_done(c, skipped, done, total);
        };
        if (tty_)
            p.on_simulation_done = [this](const SweepCase& c, int done, int total) {
                simulation_done(c, done, total);
            };
        // Under mpirun a rank that dies ends the job: Open MPI sends SIGTERM to the other
        // ranks. They stop their case between heater blocks (nothing of it is written), as on
        // a signal to a single process, and rank 0 says how to go on.
        p.cancel = stop;
        return p;
    }
    int finished() const { return finished_; }
    double elapsed() const { return ProgressPrinter::seconds_since(start_); }

  private:
    void case_done(const SweepCase& c, bool skipped, int done, int total) {
        finished_ = done;
        if (quiet_) return;
        std::lock_guard lock(mutex_);
        const std::string values = case_values(sweep_, c);
        std::fprintf(stderr, "%scase %d/%d %s (%s), %.1f s elapsed, ~%.0f s left%s",
                     tty_ ? "\r\033[K" : "", done, total, skipped ? "already done" : "done",
                     values.c_str(), elapsed(), elapsed() / done * (total - done),
                     tty_ && done < total ? "" : "\n");
    }
    void simulation_done(const SweepCase& c, int done, int total) {
        if (quiet_) return;
        std::lock_guard lock(mutex_);
        std::fprintf(stderr, "\r\033[Kcase %d/%zu running: simulations %d/%d, %.1f s elapsed",
                     c.index + 1, sweep_.size(), done, total, elapsed());
    }

    const Sweep& sweep_;
    bool quiet_;
    bool tty_ = ::isatty(STDERR_FILENO);
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
    int finished_ = 0;
};

// A stopped sweep keeps its finished cases: rank 0 says how many and how to go on.
int sweep_stopped(const RunOptions& o, const Sweep& sweep, int finished) {
    if (cluster::is_root())
        std::fprintf(stderr,
                     "ewhflex sweep: stopped%s%s: %d of %zu cases are finished in %s, each "
                     "checked by its manifest. Run the same command again to resume: it "
                     "skips the finished cases and reruns the others.\n",
                     cluster::size() > 1 ? ": a rank of the job ended or the job was stopped" : "",
                     cluster::size() == 1 && stop_signal()
                         ? (" by " + signal_name(stop_signal())).c_str()
                         : "",
                     finished, sweep.size(), o.out.c_str());
    return EXIT_INTERNAL;
}

int command_sweep(const RunOptions& o, const std::atomic<bool>* stop) {
    const auto start = std::chrono::steady_clock::now();
    SweepSetUp up;
    set_up_sweep(o, up);
    const Sweep& sweep = *up.sweep;
    // Under mpirun the cases are handed out over the ranks (sweep_schedule.hpp); rank 0 alone
    // reports.
    const int ranks = cluster::size();
    const bool quiet = o.quiet || !cluster::is_root();
    if (!quiet)
        std::fprintf(stderr,
                     "ewhflex sweep: %zu cases over %zu axes, %s of output, kernel %s, %d "
                     "threads%s\n",
                     sweep.size(), sweep.axes.size(),
                     megabytes(sweep.estimated_output_bytes).c_str(),
                     std::string(up.kernel->name).c_str(), up.threads.running,
                     ranks > 1 ? (" per rank, " + std::to_string(ranks) + " ranks").c_str() : "");
    SweepReporter reporter(sweep, quiet, start);
    std::vector<std::string> written;
    try {
        written = run_sweep(sweep, o.out, *up.kernel, up.threads.running, reporter.progress(stop));
    } catch (const Cancelled&) {
        return sweep_stopped(o, sweep, reporter.finished());
    }
    if (!cluster::is_root()) return 0;
    const auto failure = up.figures ? up.figures->draw(up.threads.running) : std::nullopt;
    if (!o.quiet)
        std::cout << "wrote " << fmt::format("{}", fmt::join(written, ", "))
                  << " and cases/NNNN/ into " << o.out << " in " << reporter.elapsed() << " s\n";
    return failure ? figures_failed(*failure, o.out) : 0;
}

int command_info(const RunOptions& o) {
    if (!cluster::is_root()) return 0;  // one report per job, not per rank
    set_data_dir_option(o.data_dir);
    std::cout << "ewhflex " << EWHFLEX_VERSION << "\n";
    std::cout << "kernels (best first):\n";
    const kernels::Kernel& best = kernels::select_kernel("best");
    for (const kernels::Kernel& k : kernels::kernel_table())
        std::cout << "  " << k.name << ": compiled, " << k.lanes << " lanes, "
                  << (k.available() ? "available" : "not available on this CPU/OS")
                  << (k.name == best.name ? "  <- best" : "") << "\n";
    try {
        const kernels::Kernel& selected = kernels::select_kernel("");
        std::cout << "selected: " << selected.name
                  << (std::getenv("EWHFLEX_ARCH") ? " (from EWHFLEX_ARCH)" : " (best available)")
                  << "\n";
    } catch (const std::invalid_argument& e) {
        std::cout << "selected: none: " << e.what() << "\n";  // the message names its origin
    }
    std::cout << "threads: " << tbb::info::default_concurrency() << " (default; --threads N)\n";
    const std::string mpi = cluster::mpi_library();
    if (mpi.empty())
        std::cout << "mpi: not compiled in (single process)\n";
    else
        std::cout << "mpi: " << mpi << ", " << cluster::size()
                  << (cluster::size() == 1 ? " rank (standalone; run under mpirun for more)\n"
                                           : " ranks\n");
    try {
        const Location& data = data_dir();
        std::cout << "data: " << data.path.string() << " (" << data.found_by << ")\n";
    } catch (const InputError& e) {
        std::cout << "data: none: " << e.what() << "\n";
    }
    const Location plotter = plotter_script();
    std::cout << "plotter: " << (plotter.path.empty() ? "none" : plotter.path.string()) << " ("
              << plotter.found_by << ")\n";
    return 0;
}

struct BatteryOptions {
    std::string dir;
    std::string year;  // parsed by whole_option(), for its messages
    std::string out;
    bool quiet = false;
};

// The VBAT file names neither the run's own files nor a file of its folder: a stray CSV in a
// run folder makes the folder incomplete for every reader that checks its manifest.
void refuse_battery_out(const BatteryOptions& o) {
    const std::filesystem::path out(o.out);
    const std::filesystem::path parent = out.parent_path().empty() ? "." : out.parent_path();
    std::error_code ec;
    if (std::filesystem::equivalent(parent, o.dir, ec))
        throw InputError("--out", 0, 0,
                         quote_value(o.out) +
                             " is inside the run folder; expected a file outside it (a file the "
                             "run did not write makes the folder incomplete for its readers)");
    refuse_outputs_that_cannot_be_replaced({out});
}

int command_battery(const BatteryOptions& o) {
    const int year = int(*whole_option("--year", o.year, 1, 9999));
    refuse_battery_out(o);
    // The refined battery: it over-promises less than the SPEC one (docs/model.md §22).
    const std::vector<AreaMonthBattery> batteries =
        read_run_batteries(o.dir, BatteryModel::refined);
    const std::string text =
        vbat_year_csv(batteries, year, (std::filesystem::path(o.dir) / "battery.csv").string());
    write_file_atomically(o.out, text);
    if (!o.quiet) {
        const auto lines = std::size_t(std::count(text.begin(), text.end(), '\n'));
        const std::size_t areas = (lines - 1) / VBAT_HOURS;  // below the header
        std::cout << "wrote " << o.out << ": " << VBAT_HOURS << " hours of " << year << " for "
                  << areas << (areas == 1 ? " area" : " areas")
                  << (leap_year(year) ? " (a leap year: 29 February left out)" : "") << "\n";
    }
    return 0;
}

// Every command takes the data folder (data_location.hpp says where it is looked for otherwise).
void add_data_dir_option(CLI::App& command, RunOptions& o) {
    command.add_option("--data-dir", o.data_dir,
                       "Folder of the data tables and scenarios/paper.toml (default: "
                       "EWHFLEX_DATA_DIR, else the one installed beside the program)");
}

// The options that `run` and `sweep` share: they override every scenario they run.
void add_common_options(CLI::App& command, RunOptions& o) {
    add_data_dir_option(command, o);
    command.add_option("--heaters", o.heaters, "Simulated heaters per sub-aggregate (N), 1..10^8");
    command.add_option("--seed", o.seed, "Random seed (0..4294967295)");
    command.add_option("--threads", o.threads, "Worker threads, 1..1024 (default: all cores)");
    command.add_option("--arch", o.arch,
                       "Kernel: best, or one that 'ewhflex info' lists (avx512bw, avx2, neon64, "
                       "reference); default: best available, or the EWHFLEX_ARCH environment "
                       "variable");
    command.add_option("--out", o.out, "Output folder (created; files replaced only on success)")
        ->required();
    command.add_flag("-q,--quiet", o.quiet, "No progress and no summary");
    command.add_flag(
        "--no-plots", o.no_plots,
        "Do not draw the figures into OUT/figures (tools/plot.py, python3-matplotlib)");
}

}  // namespace

int main(int argc, char** argv) {
    const ewhflex::cluster::Session session(argc, argv);
    CLI::App app{
        "ewhflex: how much a fleet of domestic electric water heaters can raise or lower its\n"
        "power, for how long, at what time of day, per month and area (Monte Carlo method of\n"
        "Conte et al., 'Flexibility Evaluation of Domestic Electric Water Heater Aggregates').\n"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("ewhflex ") + EWHFLEX_VERSION);
    app.footer(output_tables_help() +
               "\nExit codes: 0 success, 2 bad input (the message names file, line and value), "
               "1 internal failure.\nRun 'ewhflex <command> --help' for the options of a command.");

    RunOptions o;
    CLI::App* run = app.add_subcommand(
        "run",
        "Simulate a scenario and write the outputs listed in 'ewhflex --help' and figures/\n"
        "into --out. Without SCENARIO, the paper's case (data/scenarios/paper.toml) is run.\n"
        "Options given here override the scenario file.");
    run->add_option("scenario", o.scenario, "Scenario file (TOML); default: the paper's case");
    run->add_option("--areas", o.areas, "Areas to evaluate, comma separated, e.g. Sicily,Italy");
    run->add_option("--months", o.months, "Months 1..12, comma separated, e.g. 2,8");
    add_common_options(*run, o);

    CLI::App* sweep = app.add_subcommand(
        "sweep",
        "Run a sweep: a base scenario and axes whose Cartesian product makes the cases\n"
        "(data/sweeps/*.toml). Writes one long table per kind with a 'case' column and one\n"
        "column per swept parameter, plus cases.csv. Each finished case is kept in\n"
        "OUT/cases/NNNN/; rerunning an interrupted sweep skips finished cases.");
    sweep->add_option("sweep", o.scenario, "Sweep file (TOML)")->required();
    add_common_options(*sweep, o);

    CLI::App* info = app.add_subcommand("info",
                                        "Print compiled, available and selected kernels, "
                                        "threads, version, and the data folder in use");
    add_data_dir_option(*info, o);

    BatteryOptions b;
    CLI::App* battery = app.add_subcommand(
        "battery",
        "Write the refined virtual battery of a run (its battery.csv, docs/battery.md) as a\n"
        "year of hours in the form of PNNL's VBAT: 8760 rows per area, hour_of_year 1..8760\n"
        "and the hour's timestamp on the run's clock, each day taking its month's battery hour\n"
        "by hour. upper_power (u_up_refined) and lower_power (u_down_refined) in MW,\n"
        "upper_energy (e_up_refined) and lower_energy (e_down_refined) in MWh, all magnitudes (a "
        "dispatch LP bounds the charging power\n"
        "by [-lower_power, upper_power] and the stored energy by [-lower_energy,\n"
        "upper_energy]), then base_power (MW) and alpha_per_h (leakage, 1/h). In a leap year\n"
        "29 February is left out (8760 hours, every other date kept). The run must cover all\n"
        "12 months.");
    battery->add_option("dir", b.dir, "Folder of a finished run (ewhflex run --out DIR)")
        ->required();
    battery->add_option("--year", b.year, "Calendar year of the timestamps, 1..9999")->required();
    battery->add_option("--out", b.out, "CSV file to write (replaced whole, never in part)")
        ->required();
    battery->add_flag("-q,--quiet", b.quiet, "No summary line");

    // Under mpirun every rank parses the same command line: rank 0 alone reports its errors.
    const bool reports = ewhflex::cluster::is_root();
    for (const auto& problem : {unknown_command(app, argc, argv), empty_equals_value(argc, argv)})
        if (problem) {
            if (reports) std::cerr << "ewhflex: error: " << *problem << "\n";
            return EXIT_BAD_INPUT;
        }
    try {
        app.parse(argc, argv);
        refuse_empty_values(app);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        if (reports) std::cerr << "ewhflex: error: " << cli_error_message(e) << "\n";
        return EXIT_BAD_INPUT;
    } catch (const InputError& e) {
        if (reports) std::cerr << "ewhflex: error: " << e.what() << "\n";
        return EXIT_BAD_INPUT;
    }
    const std::atomic<bool>* stop = stop_on_signals();
    int code = EXIT_INTERNAL;
    try {
        if (*run) code = command_run(o, stop);
        if (*sweep) code = command_sweep(o, stop);
        if (*info) code = command_info(o);
        if (*battery) code = command_battery(b);
    } catch (const Cancelled&) {
        if (cluster::is_root())
            std::fprintf(stderr,
                         "ewhflex: stopped%s before the outputs were written: nothing "
                         "was written and --out is as it was\n",
                         stop_signal() ? (" by " + signal_name(stop_signal())).c_str() : "");
        code = EXIT_INTERNAL;
    } catch (const RankFailure& e) {  // agreed by every rank: one message, no abort
        if (!e.message().empty()) std::cerr << "ewhflex: " << e.message() << "\n";
        code = e.exit_code();
    } catch (...) {
        const ErrorReport report = report_of(std::current_exception());
        std::cerr << "ewhflex: " << report.message << "\n";
        // Under mpirun an error on one rank during the simulation ends the whole job: the
        // others would wait for it.
        cluster::abort_job(report.exit_code);
        code = report.exit_code;
    }
    // Every object that cleans up (the output folder's lock and staging) is gone by now.
    if (stop_signal()) return end_by_stop_signal(cluster::size() > 1);
    return code;
}
