#include "product_results.hpp"

#include <cmath>
#include <limits>

#include "run_table.hpp"

namespace ewhflex {
namespace {

const DispatchResult& dispatch_of(const std::vector<DispatchResult>& dispatches, std::size_t area,
                                  int month, Direction d, int start, const Product& p) {
    for (const DispatchResult& r : dispatches)
        if (r.area == area && r.month == month && r.spec.direction == d &&
            r.spec.start_min == start && r.spec.window_min == p.window_min &&
            r.spec.rebound_cap == p.rebound_cap)
            return r;
    throw std::logic_error("qualify_products: a product's dispatch was not run");
}

ProductResult qualify(const std::vector<DispatchResult>& dispatches, std::size_t area, int month,
                      std::size_t index, const Product& p, Direction d) {
    ProductResult q;
    q.area = area;
    q.month = month;
    q.product = index;
    q.direction = d;
    double lowest = std::numeric_limits<double>::infinity();
    for (int start : p.starts) {
        const DispatchResult& r = dispatch_of(dispatches, area, month, d, start, p);
        const double lo = firm_lower_bound(r, p.confidence);
        if (std::isnan(lo)) {
            q.firm_lo_mw = lo;
            q.binding_start_min = start;
            q.criterion = "no_interval";
            return q;
        }
        if (lo < lowest) {
            lowest = lo;
            q.firm_lo_mw = lo;
            q.binding_start_min = start;
            q.rebound_peak_mw = r.rebound_peak_mw;
        }
    }
    if (!p.resolvable()) {
        // A bid is reached within the first minute: a full activation time under one minute
        // is below what a 1-minute step can show, so it is never passed.
        q.criterion = "not_resolvable";
    } else if (q.firm_lo_mw >= p.min_mw) {
        q.qualified_mw = q.firm_lo_mw;
        q.criterion = "firm_lower_bound";
    } else {
        q.criterion = "below_minimum";
    }
    return q;
}

}  // namespace

std::vector<ProductResult> qualify_products(const RunTable& run,
                                            const std::vector<Product>& products,
                                            const std::vector<DispatchResult>& dispatches) {
    std::vector<ProductResult> out;
    for (std::size_t a = 0; a < run.areas.size(); ++a)
        for (int month : run.months)
            for (std::size_t i = 0; i < products.size(); ++i)
                for (Direction d : products[i].directions)
                    out.push_back(qualify(dispatches, a, month, i, products[i], d));
    return out;
}

}  // namespace ewhflex
