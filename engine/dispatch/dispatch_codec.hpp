// A dispatch's result as bytes, for the ranks that compute dispatches to send them to rank 0
// (docs/scale-out.md, "Dispatches"): every field of DispatchResult, doubles as their 8 bytes,
// so that rank 0 places the very bits the rank computed.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "dispatch_run.hpp"

namespace ewhflex {

void append_dispatch_result(const DispatchResult& r, std::vector<std::byte>& out);

// The result that starts at `at` in `bytes`; `at` is moved past it. Throws std::runtime_error
// when the bytes end inside it.
DispatchResult read_dispatch_result(std::span<const std::byte> bytes, std::size_t& at);

}  // namespace ewhflex
