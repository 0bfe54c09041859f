// Cooperative cancellation of a run: the caller sets a flag (e.g. on Ctrl-C in Python) and the
// simulation stops between heater blocks by throwing Cancelled, so no result is produced and
// nothing is written.
#pragma once

#include <atomic>
#include <stdexcept>

namespace ewhflex {

class Cancelled : public std::runtime_error {
  public:
    Cancelled() : std::runtime_error("run cancelled") {}
};

inline void throw_if_cancelled(const std::atomic<bool>* cancel) {
    if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

}  // namespace ewhflex
