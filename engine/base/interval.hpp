// Monte Carlo uncertainty from R independent replicas: the full-sample estimate is (nearly)
// the mean of the replica estimates, so its standard error is sd(replicas) / sqrt(R) and a
// 95 % interval is estimate +- t(0.975, R - 1) * SE (Student's t: R is small).
#pragma once

#include <span>

namespace ewhflex {

class Interval {
  public:
    explicit Interval(int replicas);
    // NaN when there is a single replica: no spread, no interval.
    double standard_error(std::span<const double> replica_values) const;
    double half_width(std::span<const double> replica_values) const;
    // Estimated bias of a full-sample estimate whose bias scales like 1/sqrt(N), such as the
    // minimum of a noisy profile over a window: each replica has sqrt(R) times the full
    // sample's bias, so bias = (mean(replicas) - full) / (sqrt(R) - 1). Zero with one replica.
    double bias(std::span<const double> replica_values, double full_estimate) const;
    double t_quantile() const { return t975_; }

  private:
    int replicas_;
    double t975_;
};

}  // namespace ewhflex
