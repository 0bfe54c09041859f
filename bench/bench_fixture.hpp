// Real scenario data for the benchmarks: the paper's scenario, zone B, class 80 l, August,
// households and one day of draws of one block, exactly as a run would make them.
#pragma once

#include "block_inputs.hpp"
#include "draw_model.hpp"
#include "inputs.hpp"
#include "kernel_table.hpp"
#include "model_run.hpp"
#include "scenario.hpp"

namespace ewhflex::bench {

struct PaperBlock {
    Scenario scenario;
    Inputs inputs;
    DrawModel draws;
    kernels::StepParams params;
    BlockId id;
    kernels::HouseholdBlock households;
    kernels::ThermalBlock initial;
    FlowRows flows;

    static PaperBlock& get() {
        static PaperBlock block;
        return block;
    }

  private:
    PaperBlock()
        : scenario(load_scenario(default_scenario_path())),
          inputs(load_inputs(scenario)),
          draws(scenario, inputs.hot_water_share_percent),
          params(make_step_params(scenario, inputs.classes[1], inputs.cold_water_c[7],
                                  inputs.ambient_c.at("B")[7], scenario.base_setpoint_c)),
          id{scenario.seed, subaggregate_type_id("B", "80l"), 0, kernels::BLOCK_HEATERS},
          flows(draws.max_duration_min()) {
        const kernels::Kernel& k = kernels::select_kernel("reference");
        sample_households(scenario, id, k.philox_batch, households, initial);
        flows.add_day(draws, id, 0, k.philox_batch);
    }
};

}  // namespace ewhflex::bench
