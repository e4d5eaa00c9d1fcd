#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace placegrasp {

/// Union–find over the indices 0 … n−1 (path halving), for counting and naming connected
/// components.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), size_t{0});
  }

  /// The representative of i's set.
  size_t Find(size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }

  /// Merges a's set into b's; b's representative names the union.
  void Join(size_t a, size_t b) {
    const size_t root = Find(b);
    parent_[Find(a)] = root;
  }

 private:
  std::vector<size_t> parent_;
};

}  // namespace placegrasp
