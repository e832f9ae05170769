#include "metrics/huge_page_allocator.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace footfall {
namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;

std::uintptr_t RoundUp(std::uintptr_t v) { return (v + kHugePage - 1) & ~(kHugePage - 1); }

}  // namespace

void* AllocateRowBlock(std::size_t bytes) {
  if (bytes < kHugePageMinBytes) return ::operator new(bytes);
  // Map one huge page more than needed, then unmap the parts before the first
  // 2 MiB boundary and after the block.
  const std::uintptr_t size = RoundUp(bytes);
  void* raw =
      ::mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t raw_begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t begin = RoundUp(raw_begin);
  const std::uintptr_t end = begin + size;
  if (begin > raw_begin) ::munmap(raw, begin - raw_begin);
  if (raw_begin + size + kHugePage > end) {
    ::munmap(reinterpret_cast<void*>(end), raw_begin + size + kHugePage - end);
  }
  ::madvise(reinterpret_cast<void*>(begin), size, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(begin);
}

void FreeRowBlock(void* block, std::size_t bytes) noexcept {
  if (bytes < kHugePageMinBytes) {
    ::operator delete(block);
    return;
  }
  ::munmap(block, RoundUp(bytes));
}

}  // namespace footfall
