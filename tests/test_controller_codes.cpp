// The dispatch controller's codes and counts (kernels::ControllerCodesFn, docs/model.md §20)
// of every compiled kernel against the rule written out with integers, heater by heater: the
// bins at their edges (the parts' limits, each fine bin's lower edge and the floats next to
// them, -0), the switching limits theta_max and theta_lo and the floats next to them, random
// temperatures over and beyond the bins' range, full and partial blocks, the coarsest and the
// finest bins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "kernel_table.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::ControllerBins;
using kernels::ControllerCounts;
using kernels::ThermalBlock;

// The bin of docs/model.md §20 as integers: 1 degC below -16 (from -64), `fine` bins over
// [-16, 16), 1 degC from 16 (to 32), each part clamped to its own range.
std::uint32_t expected_bin(float theta, int fine) {
    constexpr int below = kernels::CONTROLLER_BINS_BELOW, above = kernels::CONTROLLER_BINS_ABOVE;
    if (theta < -16.0f)
        return std::uint32_t(std::clamp(int(std::floor(theta + 64.0f)), 0, below - 1));
    if (theta >= 16.0f)
        return std::uint32_t(below + fine +
                             std::clamp(int(std::floor(theta - 16.0f)), 0, above - 1));
    const float scale = float(fine) / 32.0f;
    return std::uint32_t(below + std::min(fine - 1, int(std::floor((theta + 16.0f) * scale))));
}

std::uint32_t expected_code(float theta, bool on, const ControllerBins& b) {
    if (on && theta > b.theta_lo) return b.may_off_entry + expected_bin(theta, b.fine);
    if (!on && theta < b.theta_max) return b.may_on_entry + expected_bin(theta, b.fine);
    return b.none_entry;
}

// Temperatures at every edge the codes have, and random ones, with random thermostat states.
std::vector<std::pair<float, bool>> heaters(const ControllerBins& b, std::mt19937& rng) {
    std::vector<float> theta = {-80.0f, -64.0f, -63.5f, -16.0f, 16.0f,       31.5f,
                                32.0f,  40.0f,  0.0f,   -0.0f,  b.theta_max, b.theta_lo};
    for (int i = 0; i <= b.fine; ++i) theta.push_back(-16.0f + 32.0f * float(i) / float(b.fine));
    for (int i = -64; i <= 32; ++i) theta.push_back(float(i));
    const std::size_t edges = theta.size();
    for (std::size_t i = 0; i < edges; ++i) {
        theta.push_back(std::nextafter(theta[i], -INFINITY));
        theta.push_back(std::nextafter(theta[i], INFINITY));
    }
    std::uniform_real_distribution<float> anywhere(-70.0f, 40.0f);
    for (int i = 0; i < 4000; ++i) theta.push_back(anywhere(rng));
    std::vector<std::pair<float, bool>> out;
    for (float t : theta) {
        out.push_back({t, false});
        out.push_back({t, true});
    }
    std::shuffle(out.begin(), out.end(), rng);
    return out;
}

class ControllerCodesKernel : public test::KernelTest {};

TEST_P(ControllerCodesKernel, MatchTheRuleAtEveryEdge) {
    std::mt19937 rng(18);
    long checked = 0;
    for (int fine : {64, 1024})
        for (int active : {BLOCK_HEATERS, 37, 1}) {
            // Entries as a pass's type 3 of 5 has them (Stats::hist in dispatch_pass.cpp).
            const std::uint32_t count = std::uint32_t(kernels::CONTROLLER_BINS_BELOW + fine +
                                                      kernels::CONTROLLER_BINS_ABOVE);
            const ControllerBins bins{4.5f, -11.25f, fine, 6 * count, 7 * count, 10 * count};
            const std::vector<std::pair<float, bool>> all = heaters(bins, rng);
            for (std::size_t first = 0; first < all.size(); first += std::size_t(active)) {
                ThermalBlock st{};
                ControllerCounts want;
                const int n = std::min(active, int(all.size() - first));
                for (int i = 0; i < n; ++i) {
                    const auto [theta, on] = all[first + std::size_t(i)];
                    st.theta_c[i] = theta;
                    st.on[i] = on ? 1.0f : 0.0f;
                    want.on += on;
                    want.on_below_max += on && theta < bins.theta_max;
                    want.may_on += !on && theta < bins.theta_max;
                    want.may_off += on && theta > bins.theta_lo;
                }
                // Lanes past the active ones hold stale states, which must not count.
                for (int i = n; i < BLOCK_HEATERS; ++i) {
                    st.theta_c[i] = -20.0f;
                    st.on[i] = 1.0f;
                }
                std::uint32_t codes[BLOCK_HEATERS];
                std::fill(std::begin(codes), std::end(codes), 0xdeadbeefu);
                const ControllerCounts got = kernel().controller_codes(st, n, bins, codes);
                for (int i = 0; i < BLOCK_HEATERS; ++i) {
                    const std::uint32_t code =
                        i < n ? expected_code(st.theta_c[i], st.on[i] > 0.5f, bins)
                              : bins.none_entry;
                    ASSERT_EQ(codes[i], code)
                        << kernel().name << ", fine " << fine << ", lane " << i << " of " << n
                        << ", theta " << st.theta_c[i] << ", on " << st.on[i];
                }
                ASSERT_EQ(got.on, want.on);
                ASSERT_EQ(got.on_below_max, want.on_below_max);
                ASSERT_EQ(got.may_on, want.may_on);
                ASSERT_EQ(got.may_off, want.may_off);
                checked += n;
            }
        }
    EXPECT_GT(checked, 20000);
}

INSTANTIATE_TEST_SUITE_P(Kernels, ControllerCodesKernel, test::every_kernel(), test::kernel_name);

}  // namespace
}  // namespace ewhflex
