// What a fleet qualifies for (docs/model.md §21): per area, month, product and fleet
// direction, the smallest lower bound of the firm MW over the product's starts, at the
// product's confidence, if it reaches the minimum size.
#pragma once

#include <string>
#include <vector>

#include "activation.hpp"
#include "dispatch_run.hpp"
#include "products.hpp"

namespace ewhflex {

struct RunTable;

struct ProductResult {
    std::size_t area = 0;
    int month = 0;
    std::size_t product = 0;  // index into the scenario's products
    Direction direction = Direction::Up;
    double qualified_mw = 0.0;  // the binding lower bound, or 0 below the minimum size
    double firm_lo_mw = 0.0;    // the binding start's lower bound at the product's confidence
    int binding_start_min = 0;
    // "firm_lower_bound" (qualified at the binding start), "below_minimum",
    // "not_resolvable" (full activation under the 1-minute step), "no_interval" (1 replica)
    std::string criterion;
    double rebound_peak_mw = 0.0;  // of the binding start's dispatch
};

// `dispatches` as run_dispatches() returns them for scenario_dispatches(s, products).
std::vector<ProductResult> qualify_products(const RunTable& run,
                                            const std::vector<Product>& products,
                                            const std::vector<DispatchResult>& dispatches);

}  // namespace ewhflex
