#pragma once
// Union-find over indices 0..count-1: which bodies the joints connect.

#include <cstddef>
#include <numeric>
#include <vector>

namespace gac {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count) : parent_(count) { std::iota(parent_.begin(), parent_.end(), 0); }

  /// The representative of `index`'s set.
  std::size_t root(std::size_t index) {
    while (parent_[index] != index) index = parent_[index] = parent_[parent_[index]];
    return index;
  }
  /// Joins the sets of `a` and `b`; false when they were one set already (a joint between
  /// them closes a loop).
  bool join(std::size_t a, std::size_t b) {
    a = root(a);
    b = root(b);
    if (a == b) return false;
    parent_[a] = b;
    return true;
  }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace gac
