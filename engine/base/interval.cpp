#include "interval.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace ewhflex {

Interval::Interval(int replicas)
    : replicas_(replicas),
      t975_(replicas > 1 ? boost::math::quantile(boost::math::students_t(replicas - 1), 0.975)
                         : std::numeric_limits<double>::quiet_NaN()) {}

double Interval::standard_error(std::span<const double> v) const {
    if (replicas_ < 2) return std::numeric_limits<double>::quiet_NaN();
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= double(v.size());
    double squares = 0.0;
    for (double x : v) squares += (x - mean) * (x - mean);
    return std::sqrt(squares / double(v.size() - 1) / double(v.size()));
}

double Interval::half_width(std::span<const double> v) const {
    return t975_ * standard_error(v);
}

double Interval::bias(std::span<const double> v, double full_estimate) const {
    if (replicas_ < 2) return 0.0;
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= double(v.size());
    return (mean - full_estimate) / (std::sqrt(double(replicas_)) - 1.0);
}

}  // namespace ewhflex
