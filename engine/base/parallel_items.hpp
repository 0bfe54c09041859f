// tbb::parallel_for over items [0, n) whose end ThreadSanitizer sees: Debian's libtbb is not
// instrumented, so TBB's own join is not; a counter that every task releases and the caller
// acquires after the loop orders the caller after everything the tasks wrote (their
// enumerable_thread_specific parts included).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>

namespace ewhflex {

template <class F>
void parallel_items(std::size_t n, std::size_t grain, const F& f) {
    std::atomic<std::size_t> done{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i < r.end(); ++i) f(i);
                          done.fetch_add(r.size(), std::memory_order_release);
                      });
    if (done.load(std::memory_order_acquire) != n)
        throw std::logic_error("parallel_items: not every item ran");
}

}  // namespace ewhflex
