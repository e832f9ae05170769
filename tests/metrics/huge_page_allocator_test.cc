#include "metrics/huge_page_allocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

namespace footfall {
namespace {

TEST(HugePageAllocatorTest, LargeBlocksStartOnA2MiBBoundary) {
  RowVector<std::int64_t> v(3 * kHugePageMinBytes / sizeof(std::int64_t));
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % (std::uintptr_t{1} << 21), 0u);
  std::iota(v.begin(), v.end(), 0);
  EXPECT_EQ(v.back(), static_cast<std::int64_t>(v.size()) - 1);
}

TEST(HugePageAllocatorTest, VectorsGrowFromSmallToLargeAndBack) {
  // Growth crosses kHugePageMinBytes: blocks come from operator new first, then
  // from their own mappings; every element survives each move.
  RowVector<std::int32_t> v;
  const std::size_t n = 2 * kHugePageMinBytes / sizeof(std::int32_t);
  for (std::size_t k = 0; k < n; ++k) v.push_back(static_cast<std::int32_t>(k));
  for (std::size_t k = 0; k < n; k += 4099) ASSERT_EQ(v[k], static_cast<std::int32_t>(k));
  v.resize(10);
  v.shrink_to_fit();
  EXPECT_EQ(v[9], 9);
  RowVector<std::int32_t> copy = v;
  EXPECT_EQ(copy, v);
}

}  // namespace
}  // namespace footfall
