// The dispatch's priority controller (docs/model.md §20) against an activation event, per
// heater-minute, on the same fleet: Sicily in August (every zone and class of the area),
// N heaters per type, a 60-minute window from 03:00, one thread. The event condition is the
// open-loop step as the dispatch itself steps it (TypeFleet::on_counts: every heater switched
// to max-OC at the start through step_transition, then the held condition through
// step_block), from the same base states and the same sparse flows. The two differ only by
// the controller, which is the cost the issue's target ("a candidate pass at most 3x an event
// condition") is about; event_day in bench_kernels is a run's event path on dense rows.
#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>

#include "dispatch_run.hpp"
#include "dispatch_table.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "simulation.hpp"

namespace {

using namespace ewhflex;

constexpr int START_MIN = 3 * 60, WINDOW_MIN = 60;

Scenario sicily_august(long heaters) {
    Scenario s = load_scenario(default_scenario_path());
    s.run().heaters = heaters;
    s.run().t0min_profiles = 2000;
    s.run().months = {8};
    s.run().areas = {"Sicily"};
    return s;
}

// The area's fleet at 03:00 of the measured day. The nominal MW and set points are a small
// run's (they do not depend on N); the fleets are N heaters per type.
struct SicilyFleet {
    explicit SicilyFleet(long heaters)
        : small(sicily_august(640)),
          s(sicily_august(heaters)),
          in(load_inputs(s)),
          kernel(kernels::select_kernel("")),
          run(run_model(small, in, kernel)),
          draws(s, in.hot_water_share_percent),
          context{s, in, run.types, run.nominal_mw, run.set_points, draws, kernel, nullptr, {}},
          month(month_fleets(context, 0, 0)) {
        for (TypeFleet& f : month.fleets) f.advance_to(START_MIN, kernel);
        fleet = area_fleet(context, month, 0, 0, -1, s.run().heaters);
    }
    static SicilyFleet& get(long heaters) {
        static std::map<long, std::unique_ptr<SicilyFleet>> fleets;
        std::unique_ptr<SicilyFleet>& f = fleets[heaters];
        if (!f) f = std::make_unique<SicilyFleet>(heaters);
        return *f;
    }

    Scenario small, s;
    Inputs in;
    const kernels::Kernel& kernel;
    ModelRun run;
    DrawModel draws;
    DispatchContext context;
    MonthFleets month;
    ControlledFleet fleet;
};

void per_heater_minute(benchmark::State& state, double heater_minutes, const std::string& label) {
    state.counters["ns_per_heater_minute"] =
        benchmark::Counter(double(state.iterations()) * heater_minutes,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.SetLabel(label);
}

// The heaters of a controlled fleet: every block of its types, or its replica's.
long fleet_heaters(const ControlledFleet& fleet) {
    long n = 0;
    for (const FleetType& t : fleet.types)
        for (const FleetBlock& b : t.fleet->blocks())
            if (fleet.replica < 0 || b.replica == fleet.replica) n += b.households.active_heaters;
    return n;
}

// One candidate bid over the window (direction up or down) on `fleet`, against its own base,
// stepped to the window's end even if it fails (a failing bid stops earlier and costs less).
// The bid is half the power limit of the first minute, so that the controller switches every
// minute.
void time_candidate_pass(benchmark::State& state, const ControlledFleet& fleet,
                         const kernels::Kernel& kernel) {
    const int sign = int(state.range(1));
    tbb::task_arena one(1);
    std::vector<double> base;
    double bid = 0.0;
    one.execute([&] {
        const std::vector<double> zero(WINDOW_MIN, 0.0);
        base = run_pass(fleet, {sign, 0, WINDOW_MIN, -1.0, zero}, {CandidateTrace::base()}, false,
                        kernel)[0]
                   .power_mw;
        const PassPlan first{sign, WINDOW_MIN, 1, -1.0, base};
        bid = 0.5 *
              run_pass(fleet, first, {CandidateTrace::at(0.0)}, true, kernel)[0].limit_mw.front();
    });
    const PassPlan plan{sign, WINDOW_MIN, WINDOW_MIN, -1.0, base};
    int held = 0;
    for (auto _ : state)
        one.execute([&] {
            const auto t = run_pass(fleet, plan, {CandidateTrace::at(bid)}, false, kernel);
            held = t[0].failed_at;
            benchmark::DoNotOptimize(t.data());
        });
    per_heater_minute(state, double(fleet_heaters(fleet)) * WINDOW_MIN,
                      std::string(kernel.name) + (held < 0 ? ", held" : ", failed"));
}

// The candidate on the whole area's fleet.
void BM_candidate_pass(benchmark::State& state) {
    const SicilyFleet& f = SicilyFleet::get(state.range(0));
    time_candidate_pass(state, f.fleet, f.kernel);
}

// The same candidate on one replica's sub-fleet (replica 0 of R, N / R heaters per type, every
// R-th block of each type): the searches for the interval's G_r run on such fleets, whose
// blocks lie apart in the type fleets' arrays.
void BM_replica_pass(benchmark::State& state) {
    const SicilyFleet& f = SicilyFleet::get(state.range(0));
    const int replicas = replicas_used(f.s.run());
    time_candidate_pass(
        state,
        area_fleet(f.context, f.month, 0, 0, 0, replica_heaters(f.s.run().heaters, replicas)[0]),
        f.kernel);
}

// The open-loop step of the same fleet, start and window: one event condition.
void BM_event_condition(benchmark::State& state) {
    SicilyFleet& f = SicilyFleet::get(state.range(0));
    const int sign = int(state.range(1));
    tbb::task_arena one(1);
    for (auto _ : state)
        one.execute([&] {
            for (std::size_t t = 0; t < f.month.fleets.size(); ++t) {
                const kernels::StepParams& held =
                    sign > 0 ? *f.month.held_up[t] : *f.month.held_down[t];
                benchmark::DoNotOptimize(f.month.fleets[t].on_counts(
                    held, WINDOW_MIN, WINDOW_MIN, replicas_used(f.s.run()), f.kernel));
            }
        });
    long heaters = 0;
    for (const TypeFleet& t : f.month.fleets)
        for (const FleetBlock& b : t.blocks()) heaters += b.households.active_heaters;
    per_heater_minute(state, double(heaters) * WINDOW_MIN, std::string(f.kernel.name));
}

// A small dispatch run (N = 640 a type, R = 10, up and down, windows of 1 and 4 hours from
// 03:00 and 18:00, 2-hour horizon) on every thread: wall time and the whole fleet's candidate
// passes per dispatch.
void BM_dispatch_run(benchmark::State& state) {
    Scenario s = sicily_august(640);
    s.dispatch().present = true;
    s.dispatch().dispatch_directions = {"up", "down"};
    s.dispatch().dispatch_start_min = {START_MIN, 18 * 60};
    s.dispatch().dispatch_windows_min = {60, 240};
    s.dispatch().dispatch_horizon_min = 120;
    const Inputs in = load_inputs(s);
    const kernels::Kernel& kernel = kernels::select_kernel("");
    double passes = 0.0, dispatches = 0.0;
    for (auto _ : state) {
        const ModelRun r = run_model(s, in, kernel);
        for (const DispatchResult& d : r.dispatches) passes += d.candidate_passes;
        dispatches += double(r.dispatches.size());
    }
    state.counters["candidate_passes_per_dispatch"] = passes / dispatches;
    state.SetLabel(std::string(kernel.name));
}

// The candidate pass and the event condition over the same fleets and directions.
void fleets_and_directions(benchmark::internal::Benchmark* b) {
    b->ArgNames({"N", "sign"})->Unit(benchmark::kMillisecond);
    for (long n : {2000, 10000, 100000})
        for (long sign : {1, -1}) b->Args({n, sign});
}

}  // namespace

BENCHMARK(BM_candidate_pass)->Apply(fleets_and_directions);
BENCHMARK(BM_replica_pass)->Apply(fleets_and_directions);
BENCHMARK(BM_event_condition)->Apply(fleets_and_directions);
BENCHMARK(BM_dispatch_run)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
