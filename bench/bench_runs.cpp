// Whole simulations: one sub-aggregate (N = 10^5, three operating conditions, 2 + 1 days) and
// the end-to-end paper case. Wall time on all threads: these are what users wait for.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "bench_fixture.hpp"
#include "run_table.hpp"
#include "scenario.hpp"

namespace {

using namespace ewhflex;

void BM_subaggregate_simulation(benchmark::State& state) {
    bench::PaperBlock& b = bench::PaperBlock::get();
    const kernels::Kernel& kernel = kernels::select_kernel("");
    const SimulationSetup setup{b.id.type_id,
                                {b.conditions[0], b.conditions[0], b.conditions[0]}};  // 3 OCs
    for (auto _ : state) benchmark::DoNotOptimize(simulate(b.scenario, b.draws, setup, kernel));
    const double heater_minutes = double(b.scenario.run().heaters) * OPERATING_CONDITIONS *
                                  (b.scenario.run().warmup_days + b.scenario.run().measured_days) *
                                  kernels::MINUTES_PER_DAY;
    state.counters["heater_minutes_per_s"] = benchmark::Counter(
        double(state.iterations()) * heater_minutes, benchmark::Counter::kIsRate);
    state.SetLabel(std::string(kernel.name) + ", " +
                   std::to_string(tbb::info::default_concurrency()) + " threads");
}
BENCHMARK(BM_subaggregate_simulation)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_paper_case(benchmark::State& state) {
    bench::PaperBlock& b = bench::PaperBlock::get();
    const kernels::Kernel& kernel = kernels::select_kernel("");
    Scenario s = b.scenario;
    if (state.range(0) == 12) s.run().months = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    if (state.range(0) == 12) s.run().areas = {"Italy"};
    for (auto _ : state) benchmark::DoNotOptimize(run_model(s, b.inputs, kernel));
    state.SetLabel(std::string(kernel.name) +
                   (state.range(0) == 12 ? ", Italy x 12 months" : ", paper.toml"));
}
BENCHMARK(BM_paper_case)->Arg(4)->Arg(12)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
