// A simulation's tallies per replica and item (an operating condition or an event) in one flat
// array. Block b of the N heaters belongs to replica b mod R (R = replicas_used()), so the
// replicas are independent samples of about N/R heaters whose spread gives the Monte Carlo
// uncertainty (docs/model.md §16). The counts are integers, so tables from worker threads,
// heater-block pieces or processes add element-wise in any order and give the same bits.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace ewhflex {

template <class Tally>
class ReplicaTallies {
  public:
    ReplicaTallies() = default;
    // `replicas` copies of `items`, the zero tallies of one replica (sized for their items).
    ReplicaTallies(std::size_t replicas, const std::vector<Tally>& items)
        : replicas_(replicas), items_(items.size()) {
        tallies_.reserve(replicas * items.size());
        for (std::size_t r = 0; r < replicas; ++r)
            tallies_.insert(tallies_.end(), items.begin(), items.end());
    }

    Tally& operator()(std::size_t replica, std::size_t item) {
        return tallies_[replica * items_ + item];
    }
    const Tally& operator()(std::size_t replica, std::size_t item) const {
        return tallies_[replica * items_ + item];
    }
    // The items of one replica.
    std::span<Tally> replica(std::size_t r) { return {tallies_.data() + r * items_, items_}; }
    std::size_t replicas() const { return replicas_; }
    std::size_t items() const { return items_; }
    bool empty() const { return tallies_.empty(); }

    // Element-wise sum of a table of the same shape.
    void add(const ReplicaTallies& other) {
        for (std::size_t i = 0; i < tallies_.size(); ++i) tallies_[i].add(other.tallies_[i]);
    }
    // The full sample's tally of an item: the sum over the replicas.
    Tally total(std::size_t item) const {
        Tally sum = (*this)(0, item);
        for (std::size_t r = 1; r < replicas_; ++r) sum.add((*this)(r, item));
        return sum;
    }
    // Every tally in one fixed order (replica-major), e.g. to pack the table into a message.
    template <typename Visit>
    void for_each(Visit visit) {
        for (Tally& t : tallies_) visit(t);
    }

  private:
    std::size_t replicas_ = 0, items_ = 0;
    std::vector<Tally> tallies_;
};

}  // namespace ewhflex
