// The draws of a pass's minutes side by side (engine/dispatch/window_flows.hpp): every row they
// fill is the row the block's own flows give (FleetBlock::scatter), for blocks in any order,
// windows that start and end among a minute's flows, empty blocks and minutes, past midnight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "window_flows.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;

// Blocks with draws at random minutes of the dispatch day (several lanes a minute, ascending
// minute then lane, as a fleet keeps them); block 2 has none.
std::vector<FleetBlock> blocks_with_draws() {
    std::mt19937 random(20261224);
    std::vector<FleetBlock> blocks(6);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        if (b == 2) continue;
        for (int m = 0; m < DISPATCH_DAY_MINUTES; ++m)
            for (int lane = 0; lane < BLOCK_HEATERS; ++lane)
                if (random() % 400 == 0)
                    blocks[b].flows.push_back({std::uint16_t(m), std::uint8_t(lane),
                                               4.0f + float(random() % 800) / 100.0f});
    }
    return blocks;
}

// The block's flows of minutes [from, to) as dense rows of the dispatch day, by scatter().
std::vector<float> scattered_rows(const FleetBlock& block, int from, int to) {
    std::vector<float> rows(std::size_t(DISPATCH_DAY_MINUTES) * BLOCK_HEATERS, 0.0f);
    block.scatter(from, to, 0, rows.data());
    return rows;
}

TEST(WindowFlows, FillsTheRowsTheBlocksOwnFlowsGive) {
    std::vector<FleetBlock> blocks = blocks_with_draws();
    // Every block, and a replica's every other block in reverse (any pass order).
    const std::vector<const FleetBlock*> all{&blocks[0], &blocks[1], &blocks[2],
                                             &blocks[3], &blocks[4], &blocks[5]};
    const std::vector<const FleetBlock*> some{&blocks[5], &blocks[3], &blocks[1]};
    int draws = 0;
    // A window inside the first day, one past midnight, one to the dispatch day's end.
    for (const auto& order : {all, some})
        for (const auto& [from, minutes] :
             {std::pair{180, 60}, std::pair{1380, 240}, std::pair{2640, 240}}) {
            for (FleetBlock& b : blocks) b.cursor_flow = b.first_at(from);  // the fleet's cursor
            const WindowFlows flows(order, from, minutes);
            for (std::size_t b = 0; b < order.size(); ++b) {
                const std::vector<float> rows = scattered_rows(*order[b], from, from + minutes);
                for (int t = 0; t < minutes; ++t) {
                    std::vector<float> row(BLOCK_HEATERS, std::nanf(""));  // overwritten whole
                    flows.fill_row(t, b, row.data());
                    const auto expected = rows.begin() + std::ptrdiff_t(from + t) * BLOCK_HEATERS;
                    ASSERT_TRUE(std::equal(row.begin(), row.end(), expected))
                        << "minute " << from + t << ", block " << b;
                    draws += int(std::count_if(row.begin(), row.end(),
                                               [](float lpm) { return lpm > 0.0f; }));
                }
            }
        }
    EXPECT_GT(draws, 500) << "the windows hold draws";
}

TEST(WindowFlows, RefusesFlowsReadFromAnotherMinutesPosition) {
    std::vector<FleetBlock> blocks = blocks_with_draws();
    const std::vector<const FleetBlock*> first{&blocks[0]};
    blocks[0].cursor_flow = blocks[0].first_at(600);
    EXPECT_NO_THROW(WindowFlows(first, 600, 30));
    for (std::size_t wrong : {blocks[0].first_at(600) + 1, blocks[0].first_at(599) - 1}) {
        blocks[0].cursor_flow = wrong;
        EXPECT_THROW(WindowFlows(first, 600, 30), std::logic_error) << "position " << wrong;
    }
}

}  // namespace
}  // namespace ewhflex
