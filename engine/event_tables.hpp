// The tidy tables of activation events (docs/model.md, "Activation events"), written only
// when the scenario has an [activation] table.
#pragma once

#include <string>

#include "model_run.hpp"
#include "scenario.hpp"

namespace ewhflex {

// area,month,direction,start_min,window_min,potential_mw,delivered_mw,delivered_lo_mw,
// delivered_hi_mw,delivered_mean_mw,window_energy_mwh,rebound_peak_mw,rebound_energy_mwh,
// recovery_min,net_energy_mwh,cold_share_base,cold_share_event
std::string events_csv(const Scenario& s, const ModelRun& r);
// area,month,direction,start_min,window_min,minute,base_mw,event_mw,delta_mw,delta_se_mw
std::string activation_csv(const Scenario& s, const ModelRun& r);

}  // namespace ewhflex
