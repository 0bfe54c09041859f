#include "t0min.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <boost/math/special_functions/lambert_w.hpp>
#include <functional>
#include <queue>
#include <vector>

#include "cancel.hpp"

namespace ewhflex {
namespace {

// The largest `keep` values seen, as a min-heap: the nearest-rank percentile is then the
// smallest of them. The multiset of the top values does not depend on how the profiles were
// split among threads, so neither does the percentile.
class TopValues {
  public:
    explicit TopValues(std::size_t keep) : keep_(keep) {}
    void add(double v) {
        if (heap_.size() < keep_) {
            heap_.push(v);
        } else if (v > heap_.top()) {
            heap_.pop();
            heap_.push(v);
        }
    }
    void merge(TopValues& other) {
        while (!other.heap_.empty()) {
            add(other.heap_.top());
            other.heap_.pop();
        }
    }
    double smallest() const { return heap_.top(); }
    std::size_t size() const { return heap_.size(); }

  private:
    std::size_t keep_;
    std::priority_queue<double, std::vector<double>, std::greater<>> heap_;
};

}  // namespace

QuarterVolumes quarter_volume_p99_l(const DrawModel& model, std::uint32_t seed, long profiles,
                                    const std::atomic<bool>* cancel) {
    // Nearest rank: the value at rank ceil(0.99 L) in ascending order, i.e. the smallest of
    // the L - ceil(0.99 L) + 1 largest values.
    const long rank = (99 * profiles + 99) / 100;
    const auto keep = std::size_t(profiles - rank + 1);
    using PerQuarter = std::vector<TopValues>;
    tbb::enumerable_thread_specific<PerQuarter> local(
        [keep] { return PerQuarter(QUARTERS_PER_DAY, TopValues(keep)); });

    constexpr long CHUNK = 4096;
    tbb::parallel_for(tbb::blocked_range<long>(0, profiles, CHUNK), [&](const auto& range) {
        PerQuarter& top = local.local();
        for (long j = range.begin(); j < range.end(); ++j) {
            // TBB's ranges hold many chunks: poll often enough to stop within milliseconds.
            if (j % CHUNK == 0) throw_if_cancelled(cancel);
            QuarterVolumes volume{};
            model.for_each_draw(seed, Stream::T0minDraws, 0, std::uint32_t(j), 0,
                                [&](const Draw& d) {
                                    const int end = std::min(d.start_minute + d.duration_min, 1440);
                                    for (int m = d.start_minute; m < end; ++m)
                                        volume[m / 15] += d.flow_lpm;  // w~(m) * 1 min
                                });
            for (int q = 0; q < QUARTERS_PER_DAY; ++q) top[q].add(volume[q]);
        }
    });
    PerQuarter all(QUARTERS_PER_DAY, TopValues(keep));
    for (PerQuarter& part : local)
        for (int q = 0; q < QUARTERS_PER_DAY; ++q) all[q].merge(part[q]);
    QuarterVolumes p99{};
    for (int q = 0; q < QUARTERS_PER_DAY; ++q) p99[q] = all[q].smallest();
    return p99;
}

double t0min_quarter_c(double volume_l, double capacity_l, double cold_c, double desired_c) {
    const double k = volume_l / capacity_l;
    if (k <= 0.0) return desired_c;  // no draw: T_f = T_0, so T* itself suffices
    return cold_c + (desired_c - cold_c) * k / boost::math::lambert_w0(k);
}

double t0min_c(const QuarterVolumes& p99_l, double capacity_l, double cold_c, double desired_c) {
    double t = desired_c;
    for (double v : p99_l) t = std::max(t, t0min_quarter_c(v, capacity_l, cold_c, desired_c));
    return t;
}

}  // namespace ewhflex
