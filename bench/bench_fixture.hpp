// Real scenario data for the benchmarks: the paper's scenario, zone B, class 80 l, households
// and one day of draws of one block, exactly as a run would make them, and the base-OC
// constants of the paper's four months (August first) under base-OC and max-OC.
#pragma once

#include <array>

#include "block_inputs.hpp"
#include "draw_model.hpp"
#include "inputs.hpp"
#include "kernel_table.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "thermal_table.hpp"

namespace ewhflex::bench {

struct PaperBlock {
    Scenario scenario;
    Inputs inputs;
    DrawModel draws;
    // Base-OC then max-OC in Aug, Feb, May, Nov.
    std::array<kernels::StepParams, 8> conditions;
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
          conditions{condition(8, false),  condition(2, false), condition(5, false),
                     condition(11, false), condition(8, true),  condition(2, true),
                     condition(5, true),   condition(11, true)},
          id{scenario.run().seed, subaggregate_type_id("B", "80l"), 0, kernels::BLOCK_HEATERS},
          flows(draws.max_duration_min()) {
        const kernels::Kernel& k = kernels::select_kernel("reference");
        sample_households(scenario, id, k.philox_batch, households, initial);
        flows.add_day(draws, id, 0, k.philox_batch);
    }

    kernels::StepParams condition(int month, bool max_oc) const {
        const double setpoint =
            max_oc ? scenario.thermal().max_temp_c - scenario.thermal().half_band_c()
                   : scenario.thermal().base_setpoint_c;
        return make_step_params(scenario, inputs.classes[1], inputs.cold_water_c[month - 1],
                                inputs.ambient_c.at("B")[month - 1], setpoint);
    }
};

}  // namespace ewhflex::bench
