#include "base/malloc_tuning.h"

#include <malloc.h>

#include <cstdlib>

#include <gtest/gtest.h>

namespace footfall {
namespace {

// A sweep-sized buffer comes from the heap, not from a mapping of its own.
TEST(MallocTuningTest, LargeBuffersComeFromTheHeap) {
  ASSERT_TRUE(KeepFreedMemory());
  const std::size_t mapped_before = mallinfo2().hblks;
  void* buffer = std::malloc(16 << 20);
  ASSERT_NE(buffer, nullptr);
  EXPECT_EQ(mallinfo2().hblks, mapped_before);
  std::free(buffer);
}

}  // namespace
}  // namespace footfall
