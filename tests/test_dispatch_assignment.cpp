// The dispatches of a run over ranks (engine/dispatch/dispatch_assignment.hpp,
// dispatch_codec.hpp, docs/scale-out.md "Dispatches"): every unit goes to exactly one rank in
// contiguous ranges whose costs differ by at most one unit's, the units come in the standalone
// run's order, and a result read back from its bytes has every field's bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "dispatch_assignment.hpp"
#include "dispatch_codec.hpp"
#include "run_table.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

TEST(DispatchAssignment, ContiguousRangesOfNearlyEqualCost) {
    const std::vector<std::vector<std::int64_t>> cases = {
        {450},
        {450, 450, 720, 1800},
        std::vector<std::int64_t>(97, 450),
        {1, 1, 1, 5000, 1, 1},
        // products.toml's start pattern: 1- and 4-hour bids every hour, mFRR every quarter hour.
        [] {
            std::vector<std::int64_t> c;
            for (int q = 0; q < 96; ++q)
                c.push_back(q % 4 == 0 ? 2 * 450 + 2 * 720 + 2 * 1800 : 450);
            return c;
        }()};
    for (const std::vector<std::int64_t>& costs : cases)
        for (int ranks : {1, 2, 3, 4, 7, 200}) {
            SCOPED_TRACE(testing::Message() << costs.size() << " units, " << ranks << " ranks");
            const std::vector<int> owners = unit_owners(costs, ranks);
            ASSERT_EQ(owners.size(), costs.size());
            EXPECT_TRUE(std::is_sorted(owners.begin(), owners.end()));  // contiguous ranges
            std::vector<std::int64_t> share(std::size_t(ranks), 0);
            for (std::size_t u = 0; u < costs.size(); ++u) {
                ASSERT_GE(owners[u], 0);
                ASSERT_LT(owners[u], ranks);
                share[std::size_t(owners[u])] += costs[u];
            }
            // Each rank's cost is within one unit's of the equal share: a unit goes to the
            // share that holds its midpoint.
            const double total =
                double(std::accumulate(costs.begin(), costs.end(), std::int64_t(0)));
            const double largest = double(*std::max_element(costs.begin(), costs.end()));
            for (int r = 0; r < ranks; ++r)
                EXPECT_LE(std::abs(double(share[std::size_t(r)]) - total / ranks), largest)
                    << "rank " << r;
        }
    // With as many equal units as ranks, one each.
    EXPECT_EQ(unit_owners(std::vector<std::int64_t>(4, 10), 4), (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(unit_owners(std::vector<std::int64_t>(6, 10), 2),
              (std::vector<int>{0, 0, 0, 1, 1, 1}));
}

TEST(DispatchAssignment, UnitsInTheStandaloneOrder) {
    Scenario s = test::small_paper_scenario(128, 1000, {2, 8});
    s.run().measured_days = 2;
    const std::vector<DispatchSpec> specs = {{Direction::Up, 600, 60, 120},
                                             {Direction::Up, 60, 240, 120},
                                             {Direction::Down, 600, 15, 360},
                                             {Direction::Down, 60, 60, 120}};
    const std::vector<DispatchUnit> units = dispatch_units(s.run(), specs);
    ASSERT_EQ(units.size(), s.run().months.size() * 2 * 2 * s.run().areas.size());
    std::size_t u = 0;
    for (std::size_t mi = 0; mi < s.run().months.size(); ++mi)
        for (int day = 0; day < 2; ++day)
            for (int start : {60, 600})
                for (std::size_t a = 0; a < s.run().areas.size(); ++a, ++u) {
                    EXPECT_EQ(units[u].month_index, mi);
                    EXPECT_EQ(units[u].day, day);
                    EXPECT_EQ(units[u].start_min, start);
                    EXPECT_EQ(units[u].area, a);
                    // The start's specs in spec order, and their cost 6 D + H each.
                    EXPECT_EQ(units[u].specs, start == 60 ? (std::vector<std::size_t>{1, 3})
                                                          : (std::vector<std::size_t>{0, 2}));
                    EXPECT_EQ(units[u].cost, start == 60 ? 6 * 240 + 120 + 6 * 60 + 120
                                                         : 6 * 60 + 120 + 6 * 15 + 360);
                }
}

// A result with a distinct value in every field, NaN and infinity among them.
DispatchResult sample_result(double offset) {
    DispatchResult r;
    r.area = 3;
    r.month = 11;
    r.spec = {Direction::Down, 1080, 240, 360, 0.25};
    r.measured_day = 1;
    double v = offset;
    for (double* field : {&r.firm_mw, &r.firm_lo_mw, &r.firm_hi_mw, &r.replica_mean_mw,
                          &r.open_loop_mw, &r.potential_mw, &r.battery_mw, &r.battery_refined_mw,
                          &r.rebound_peak_mw, &r.rebound_energy_mwh, &r.net_energy_mwh,
                          &r.stored_mwh_at_horizon, &r.cold_share_base, &r.cold_share_dispatch})
        *field = (v += 1.0 / 3.0);
    r.firm_lo_mw = std::numeric_limits<double>::quiet_NaN();
    r.firm_hi_mw = -std::numeric_limits<double>::infinity();
    r.recovery_min = 347;
    r.candidate_passes = 5;
    r.replica_firm_mw = {1.0 / 7.0, 2.0 / 7.0, -0.0};
    for (int t = 0; t < 600; ++t) {
        r.base_mw.push_back(offset + t / 9.0);
        r.dispatched_mw.push_back(offset - t / 11.0);
        r.delta_se_mw.push_back(t / 13.0);
    }
    return r;
}

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i])) << i;
}

void expect_same_bits(const DispatchResult& a, const DispatchResult& b) {
    EXPECT_EQ(a.area, b.area);
    EXPECT_EQ(a.month, b.month);
    EXPECT_EQ(a.spec, b.spec);
    EXPECT_EQ(a.measured_day, b.measured_day);
    EXPECT_EQ(a.recovery_min, b.recovery_min);
    EXPECT_EQ(a.candidate_passes, b.candidate_passes);
    expect_same_bits(
        {a.firm_mw, a.firm_lo_mw, a.firm_hi_mw, a.replica_mean_mw, a.open_loop_mw, a.potential_mw,
         a.battery_mw, a.battery_refined_mw, a.rebound_peak_mw, a.rebound_energy_mwh,
         a.net_energy_mwh, a.stored_mwh_at_horizon, a.cold_share_base, a.cold_share_dispatch},
        {b.firm_mw, b.firm_lo_mw, b.firm_hi_mw, b.replica_mean_mw, b.open_loop_mw, b.potential_mw,
         b.battery_mw, b.battery_refined_mw, b.rebound_peak_mw, b.rebound_energy_mwh,
         b.net_energy_mwh, b.stored_mwh_at_horizon, b.cold_share_base, b.cold_share_dispatch});
    expect_same_bits(a.replica_firm_mw, b.replica_firm_mw);
    expect_same_bits(a.base_mw, b.base_mw);
    expect_same_bits(a.dispatched_mw, b.dispatched_mw);
    expect_same_bits(a.delta_se_mw, b.delta_se_mw);
}

TEST(DispatchCodec, EveryFieldsBitsReadBack) {
    const DispatchResult first = sample_result(0.1), second = sample_result(-7.0);
    std::vector<std::byte> bytes;
    append_dispatch_result(first, bytes);
    append_dispatch_result(second, bytes);
    std::size_t at = 0;
    expect_same_bits(read_dispatch_result(bytes, at), first);
    expect_same_bits(read_dispatch_result(bytes, at), second);
    EXPECT_EQ(at, bytes.size());
}

TEST(DispatchCodec, TruncatedBytesThrow) {
    std::vector<std::byte> bytes;
    append_dispatch_result(sample_result(1.0), bytes);
    for (std::size_t keep : {std::size_t(0), std::size_t(5), bytes.size() / 2, bytes.size() - 1}) {
        const std::vector<std::byte> cut(bytes.begin(), bytes.begin() + long(keep));
        std::size_t at = 0;
        EXPECT_THROW(read_dispatch_result(cut, at), std::runtime_error) << keep << " bytes";
    }
}

}  // namespace
}  // namespace ewhflex
