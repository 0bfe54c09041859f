// The tidy tables and the run record of a model run, as text.
#pragma once

#include <string>

#include "inputs.hpp"
#include "model_run.hpp"
#include "scenario.hpp"

namespace ewhflex {

struct RunInfo {
    int threads;
    std::string kernel;
    double wall_seconds;
    int ranks = 1;  // processes the simulations were spread over (cluster.hpp)
};

// area,month,minute,base_mw,max_mw,min_mw, and their standard errors
std::string profiles_csv(const Scenario& s, const ModelRun& r);
// area,month,direction,window_min,start_min,flex_mw,raw_min_mw,flex_lo_mw,flex_hi_mw,energy_mwh
std::string flexibility_csv(const Scenario& s, const ModelRun& r);
// area,zone,class,month,nominal_mw,t0min_c,tsp_min_unclamped_c,tsp_min_c,duty_*,cold_share_*
std::string subaggregates_csv(const Scenario& s, const Inputs& in, const ModelRun& r);
// area,month,operating_condition,daily_energy_mwh,cold_episode_share
std::string energy_csv(const Scenario& s, const Inputs& in, const ModelRun& r);
// version, every resolved parameter, kernel, threads, wall time, input checksums
std::string run_json(const Scenario& s, const Inputs& in, const ModelRun& r, const RunInfo& info);
// A few lines per area and month for the terminal.
std::string run_summary(const Scenario& s, const ModelRun& r);

}  // namespace ewhflex
