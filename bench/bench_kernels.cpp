// The minute step per kernel and random-number generation alone, on real scenario data.
#include <benchmark/benchmark.h>

#include <array>

#include "bench_fixture.hpp"

namespace {

using namespace ewhflex;

// One block of 64 heaters through one day (1440 minutes), the measured variant (per-minute
// power counts and episode counts), under 1, 4 or 8 conditions in one call as a run steps
// them (the block's conditions share passes over the flows).
void BM_step_day(benchmark::State& state) {
    const kernels::Kernel& kernel = kernels::kernel_table()[std::size_t(state.range(0))];
    if (!kernel.available()) {
        state.SkipWithError("kernel not available on this CPU");
        return;
    }
    const int conditions = int(state.range(1));
    bench::PaperBlock& b = bench::PaperBlock::get();
    std::array<kernels::ThermalBlock, 8> st;
    std::array<std::array<std::int32_t, kernels::MINUTES_PER_DAY>, 8> on{};
    std::array<kernels::BlockCondition, 8> pass;
    for (int c = 0; c < conditions; ++c) {
        st[c] = b.initial;
        pass[c] = {&b.conditions[c], &st[c], on[c].data()};
    }
    for (auto _ : state) {
        kernel.step_block(b.households, b.flows.data(), {0, kernels::MINUTES_PER_DAY}, pass.data(),
                          conditions);
        benchmark::DoNotOptimize(st);
    }
    const double heater_minutes =
        double(kernels::BLOCK_HEATERS) * kernels::MINUTES_PER_DAY * conditions;
    state.counters["heater_minutes_per_s"] = benchmark::Counter(
        double(state.iterations()) * heater_minutes, benchmark::Counter::kIsRate);
    state.counters["ns_per_heater_minute"] =
        benchmark::Counter(double(state.iterations()) * heater_minutes,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.SetLabel(std::string(kernel.name));
}

// Households and one day of draws for a block: the random inputs of 64 heater-days.
void BM_generate_day(benchmark::State& state) {
    const kernels::Kernel& kernel = kernels::kernel_table()[std::size_t(state.range(0))];
    if (!kernel.available()) {
        state.SkipWithError("kernel not available on this CPU");
        return;
    }
    bench::PaperBlock& b = bench::PaperBlock::get();
    FlowRows flows(b.draws.max_duration_min());
    kernels::HouseholdBlock hh;
    kernels::ThermalBlock initial;
    std::uint32_t day = 0;
    for (auto _ : state) {
        sample_households(b.scenario, b.id, kernel.philox_batch, hh, initial);
        flows.add_day(b.draws, b.id, day++, kernel.philox_batch);
        flows.next_day();
        benchmark::DoNotOptimize(flows.data());
    }
    state.counters["ns_per_heater_day"] =
        benchmark::Counter(double(state.iterations()) * kernels::BLOCK_HEATERS,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.SetLabel(std::string(kernel.name));
}

void register_all() {
    const auto table = kernels::kernel_table();
    for (std::size_t i = 0; i < table.size(); ++i) {
        const std::string name(table[i].name);
        benchmark::RegisterBenchmark(("step_day/" + name).c_str(), BM_step_day)
            ->ArgNames({"kernel", "conditions"})
            ->Args({long(i), 1})
            ->Args({long(i), 4})
            ->Args({long(i), 8});
        benchmark::RegisterBenchmark(("generate_day/" + name).c_str(), BM_generate_day)
            ->Arg(long(i));
    }
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
