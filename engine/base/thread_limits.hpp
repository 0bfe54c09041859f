// The worker threads a run may ask for, the same for every door (the command line's
// --threads, Python's threads=): at least one, at most MAX_THREADS (more than any machine the
// engine targets, and few enough that a typo such as 10**6 is refused instead of tried).
#pragma once

namespace ewhflex {

inline constexpr int MIN_THREADS = 1;
inline constexpr int MAX_THREADS = 1024;

}  // namespace ewhflex
