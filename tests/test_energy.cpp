// Energy views (energy.csv and flexibility.csv's energy_mwh): window energies are the
// integral of the margin over the window, wrapping past midnight; daily energies integrate the
// profiles.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "flexibility.hpp"
#include "model_run.hpp"
#include "output_tables.hpp"
#include "result_tables.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

TEST(WindowEnergy, ConstantMarginGivesPowerTimesDuration) {
    const std::vector<double> margin(1440, 60.0);  // 60 MW all day
    const std::vector<int> windows{15, 60, 180};
    for (const FlexPoint& p : window_flexibility(margin, windows, 15))
        EXPECT_NEAR(p.energy_mwh, 60.0 * p.window_min / 60.0, 1e-9);
}

TEST(WindowEnergy, MatchesBruteForceIntegralIncludingMidnight) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-5.0, 20.0);
    std::vector<double> margin(1440);
    for (double& m : margin) m = u(rng);
    const std::vector<int> windows{15, 45, 180};
    for (const FlexPoint& p : window_flexibility(margin, windows, 15)) {
        double e = 0.0;
        for (int k = 0; k < p.window_min; ++k) e += margin[std::size_t((p.start_min + k) % 1440)];
        EXPECT_NEAR(p.energy_mwh, e / 60.0, 1e-9) << p.window_min << " " << p.start_min;
    }
}

TEST(DailyEnergy, IntegratesTheProfilesAndOrdersTheOperatingConditions) {
    const Scenario s = test::small_paper_scenario(640, 2000, {8});
    const Inputs& in = test::paper_inputs();
    const ModelRun r = run_model(s, in, kernels::select_kernel(""));
    std::istringstream csv(table_text(output_table("energy.csv"), {s, in, r, {1, 1, "", 0.0}}));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "area,month,operating_condition,daily_energy_mwh,cold_episode_share");
    for (const AreaMonth& am : r.area_months) {
        for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
            ASSERT_TRUE(std::getline(csv, line));
            double expected = 0.0;
            for (double p : am.profile_mw[oc]) expected += p / 60.0;
            const std::string_view name = CONDITION_KINDS[std::size_t(oc)].name;
            const double written = std::stod(line.substr(line.find(name) + name.size() + 1));
            EXPECT_NEAR(written, expected, 1e-5) << line;
        }
    }
}

}  // namespace
}  // namespace ewhflex
