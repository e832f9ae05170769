#pragma once

#include <cstddef>
#include <vector>

namespace footfall {

/// The allocator of the scorer's per-row arrays (a million rows and more): a block
/// of at least kHugePageMinBytes gets a mapping of its own, aligned to 2 MiB and
/// marked for transparent huge pages (madvise MADV_HUGEPAGE); smaller blocks come
/// from operator new.
///
/// Why: on the 2-core virtual machine of docs/benchmarks.md ("Metrics") the first
/// touch of each 4 KiB page costs about 14 us in the kernel, 3.5 ms per MB, and page
/// faults were the largest cost of `footfall score` on a million rows; a 2 MiB page
/// is faulted once (0.07 ms per MB). malloc's own large blocks are 4 KiB-aligned, so
/// advising them afterwards leaves their ends on small pages. Where transparent huge
/// pages are off the hint does nothing and the block behaves as any other.
inline constexpr std::size_t kHugePageMinBytes = std::size_t{1} << 20;

/// @throws std::bad_alloc when the memory cannot be mapped.
void* AllocateRowBlock(std::size_t bytes);
/// @pre `block` came from AllocateRowBlock(bytes).
void FreeRowBlock(void* block, std::size_t bytes) noexcept;

template <class T>
class HugePageAllocator {
 public:
  using value_type = T;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) { return static_cast<T*>(AllocateRowBlock(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { FreeRowBlock(p, n * sizeof(T)); }

  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

/// A vector of one entry per row (or per pair of rows) of a table.
template <class T>
using RowVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace footfall
