#include "test_support.hpp"

#include "activation_table.hpp"
#include "run_table.hpp"

namespace ewhflex::test {

// The paper's scenario made small enough for a test: N heaters, L T_0^min profiles, months.
Scenario small_paper_scenario(long heaters, long t0min_profiles, std::vector<int> months) {
    Scenario s = paper_scenario();
    s.run().heaters = heaters;
    s.run().t0min_profiles = t0min_profiles;
    s.run().months = std::move(months);
    return s;
}

// `s` with [activation] on: an up and a down event from one start, with one window and
// horizon (docs/model.md §19).
Scenario with_events(Scenario s, int start_min, int window_min, int horizon_min) {
    s.activation().present = true;
    s.activation().activation_directions = {"up", "down"};
    s.activation().activation_start_min = {start_min};
    s.activation().activation_start_step_min = 0;
    s.activation().activation_windows_min = {window_min};
    s.activation().activation_horizon_min = horizon_min;
    return s;
}

}  // namespace ewhflex::test
