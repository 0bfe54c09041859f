// The split of a run over ranks (engine/simulate/work_split.hpp, docs/scale-out.md): every (type,
// block) unit goes to exactly one rank, the ranks' shares differ by at most one unit (of a
// type's blocks, for event runs), and the tallies of a simulation cut into block ranges add up
// to the whole simulation's.
#include <gtest/gtest.h>

#include <vector>

#include "kernel_table.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"
#include "work_split.hpp"

namespace ewhflex {
namespace {

TEST(WorkSplit, EveryUnitOnceAndSharesWithinOne) {
    for (std::size_t types : {1u, 3u, 12u})
        for (long blocks : {1L, 5L, 16L})
            for (int ranks : {1, 2, 3, 4, 7, 40}) {
                SCOPED_TRACE(testing::Message()
                             << types << " types, " << blocks << " blocks, " << ranks << " ranks");
                std::vector<int> owners(types * std::size_t(blocks), 0);
                long smallest = long(owners.size()), largest = 0;
                for (int rank = 0; rank < ranks; ++rank) {
                    long share = 0;
                    std::size_t previous_type = 0;
                    const std::vector<Piece> pieces = rank_pieces(types, blocks, rank, ranks);
                    for (std::size_t i = 0; i < pieces.size(); ++i) {
                        const Piece& p = pieces[i];
                        ASSERT_LT(p.type, types);
                        ASSERT_LE(0, p.blocks.first);
                        ASSERT_LT(p.blocks.first, p.blocks.last);
                        ASSERT_LE(p.blocks.last, blocks);
                        if (i > 0) {
                            EXPECT_GT(p.type, previous_type);  // one piece per type
                        }
                        previous_type = p.type;
                        for (long b = p.blocks.first; b < p.blocks.last; ++b)
                            ++owners[p.type * std::size_t(blocks) + std::size_t(b)];
                        share += p.blocks.last - p.blocks.first;
                    }
                    smallest = std::min(smallest, share);
                    largest = std::max(largest, share);
                }
                for (int n : owners) EXPECT_EQ(n, 1);
                EXPECT_LE(largest - smallest, 1);
            }
}

TEST(WorkSplit, EventRunsCutEveryTypeOverAllRanks) {
    for (long blocks : {1L, 5L, 16L})
        for (int ranks : {1, 2, 3, 7}) {
            SCOPED_TRACE(testing::Message() << blocks << " blocks, " << ranks << " ranks");
            std::vector<std::vector<int>> owners(3, std::vector<int>(std::size_t(blocks), 0));
            for (int rank = 0; rank < ranks; ++rank) {
                const std::vector<Piece> pieces = rank_pieces_of_every_type(3, blocks, rank, ranks);
                ASSERT_EQ(pieces.size(), 3u);  // every rank takes part in every type
                for (std::size_t t = 0; t < 3; ++t) {
                    const BlockRange r = pieces[t].blocks;
                    EXPECT_EQ(pieces[t].type, t);
                    EXPECT_LE(r.first, r.last);
                    EXPECT_LE(r.last - r.first, (blocks + ranks - 1) / ranks);
                    for (long b = r.first; b < r.last; ++b) ++owners[t][std::size_t(b)];
                }
            }
            for (const auto& type : owners)
                for (int n : type) EXPECT_EQ(n, 1);
        }
}

TEST(WorkSplit, BlockRangesAddUpToTheWholeSimulation) {
    Scenario s = test::small_paper_scenario(5 * kernels::BLOCK_HEATERS + 7, 100, {8});
    s.run().replicas = 3;
    const Inputs& in = test::paper_inputs();
    const DrawModel draws(s, in.hot_water_share_percent);
    const EwhClass& c = test::class_named(in, "80l");
    SimulationSetup setup{subaggregate_type_id("B", c.name), {}};
    for (double sp : {65.0, 72.5})
        setup.conditions.push_back(
            make_step_params(s, c, in.cold_water_c[7], in.ambient_c.at("B")[7], sp));
    const auto& kernel = kernels::select_kernel("best");
    const SimulationResult whole = simulate(s, draws, setup, kernel);
    const long blocks = heater_blocks(s.run());
    ASSERT_EQ(blocks, 6);
    SimulationResult sum{std::vector<ConditionTally>(2), {3, std::vector<ConditionTally>(2)}};
    for (const BlockRange range : {BlockRange{0, 1}, BlockRange{1, 4}, BlockRange{4, 6}}) {
        const SimulationResult part = simulate(s, draws, setup, kernel, range);
        for (std::size_t cond = 0; cond < 2; ++cond) {
            sum.total[cond].add(part.total[cond]);
        }
        sum.replica.add(part.replica);
    }
    for (std::size_t cond = 0; cond < 2; ++cond) {
        EXPECT_EQ(sum.total[cond].on, whole.total[cond].on);
        EXPECT_EQ(sum.total[cond].episodes, whole.total[cond].episodes);
        EXPECT_EQ(sum.total[cond].cold_episodes, whole.total[cond].cold_episodes);
        for (std::size_t r = 0; r < 3; ++r) {
            EXPECT_EQ(sum.replica(r, cond).on, whole.replica(r, cond).on);
            EXPECT_EQ(sum.replica(r, cond).episodes, whole.replica(r, cond).episodes);
        }
    }
    EXPECT_GT(whole.total[0].episodes, 0);
}

}  // namespace
}  // namespace ewhflex
