#pragma once

#include <cstddef>
#include <vector>

#include "base/check.h"

namespace footfall {

/// A contiguous sequence that grows at the back and is trimmed at the front: what
/// a trajectory or a gait keeps of its recent past. std::deque would do the same,
/// but its elements sit in blocks whose length is not a power of two for most
/// element sizes, so every index (and every step of a binary search) costs a
/// division; these are the innermost loops of posing a crowd (docs/benchmarks.md).
/// Dropped elements are reclaimed in batches, so pop_front is O(1) amortised and
/// the storage is at most twice the live elements plus a small constant.
template <typename T>
class SlidingVector {
 public:
  void push_back(const T& item) { items_.push_back(item); }
  void pop_front() {
    FOOTFALL_CHECK(!empty());
    ++head_;
    if (head_ >= kMinReclaim && 2 * head_ >= items_.size()) {
      items_.erase(items_.begin(), items_.begin() + static_cast<std::ptrdiff_t>(head_));
      head_ = 0;
    }
  }

  std::size_t size() const { return items_.size() - head_; }
  bool empty() const { return size() == 0; }
  T& operator[](std::size_t i) { return items_[head_ + i]; }
  const T& operator[](std::size_t i) const { return items_[head_ + i]; }
  T& front() { return items_[head_]; }
  const T& front() const { return items_[head_]; }
  T& back() { return items_.back(); }
  const T& back() const { return items_.back(); }
  const T* begin() const { return items_.data() + head_; }
  const T* end() const { return items_.data() + items_.size(); }

 private:
  // Dropped elements reclaimed at once, at least: keeps the copying rare for the
  // handful of elements a trajectory holds.
  static constexpr std::size_t kMinReclaim = 16;

  std::vector<T> items_;
  std::size_t head_{0};
};

}  // namespace footfall
