#include "core/process_memory.h"

#include <gtest/gtest.h>

namespace {

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
constexpr bool kGlibcAllocator = true;
#else
constexpr bool kGlibcAllocator = false;  // sanitizers bring their own allocator
#endif

constexpr size_t kBlock = 1 << 20;  // about the size of a character's glTF file

// Blocks the allocator has mapped on their own, outside the heap.
int mapped_blocks() {
#if defined(__GLIBC__)
  return mallinfo2().hblks;
#else
  return 0;
#endif
}

// First in this file, so that it sees glibc's default even when every test runs in one process.
TEST(ProcessMemory, ByDefaultABigBlockIsMappedOnItsOwn) {
  if (!kGlibcAllocator) GTEST_SKIP() << "glibc's allocator only";
  const int before = mapped_blocks();
  void* block = std::malloc(kBlock);
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(mapped_blocks(), before + 1);
  std::free(block);
}

TEST(ProcessMemory, KeepingFreedMemoryTakesBigBlocksFromTheHeapAndKeepsThem) {
  if (!kGlibcAllocator) GTEST_SKIP() << "glibc's allocator only";
  untangle::keep_freed_memory();
  const int before = mapped_blocks();
  void* block = std::malloc(kBlock);
  ASSERT_NE(block, nullptr);
  static_cast<volatile char*>(block)[kBlock - 1] = 1;
  EXPECT_EQ(mapped_blocks(), before) << "the block was mapped on its own, outside the heap";
  std::free(block);
#if defined(__GLIBC__)
  // Freed, it stays with the process (free bytes in the heap), ready for the next file.
  EXPECT_GE(mallinfo2().fordblks, kBlock);
#endif
}

}  // namespace
