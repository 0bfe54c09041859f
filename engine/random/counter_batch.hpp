// Collects Philox counters of one stream and evaluates them with the kernel's vectorised
// generator: the same words as random_streams.hpp's philox(), many at a time.
#pragma once

#include <cstdint>
#include <vector>

#include "heater_block.hpp"
#include "random_streams.hpp"

namespace ewhflex {

class CounterBatch {
  public:
    void clear() {
        c1_.clear();
        c3_.clear();
    }
    // Counter {c0, c1, c2, c3}; c0 and c2 are given to run().
    void push(std::uint32_t c1, std::uint32_t c3) {
        c1_.push_back(c1);
        c3_.push_back(c3);
    }
    int size() const { return int(c1_.size()); }

    void run(kernels::PhiloxBatchFn philox, std::uint32_t seed, Stream stream, std::uint32_t c0,
             std::uint32_t c2) {
        const int n = size();
        const int padded = (n + kernels::PHILOX_BATCH_ALIGN - 1) / kernels::PHILOX_BATCH_ALIGN *
                           kernels::PHILOX_BATCH_ALIGN;
        c1_.resize(std::size_t(padded), 0);
        c3_.resize(std::size_t(padded), 0);
        out_.resize(std::size_t(4 * padded));
        stride_ = padded;
        philox({seed, std::uint32_t(stream), c0, c2, c1_.data(), c3_.data(), padded, out_.data(),
                padded});
        c1_.resize(std::size_t(n));
        c3_.resize(std::size_t(n));
    }
    // Word w (0..3) of counter i of the last run().
    std::uint32_t word(int i, int w) const { return out_[std::size_t(w * stride_ + i)]; }
    PhiloxWords words(int i) const { return {word(i, 0), word(i, 1), word(i, 2), word(i, 3)}; }

  private:
    std::vector<std::uint32_t> c1_, c3_, out_;
    int stride_ = 0;
};

}  // namespace ewhflex
