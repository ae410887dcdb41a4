#include "core/process_memory.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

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

// Whether the kernel hands out transparent huge pages to a program that asks (madvise or always).
bool huge_pages_offered() {
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  return std::getline(mode, line) && line.find("[never]") == std::string::npos;
}

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// The mapping holding `address`, as /proc/self/smaps tells it: whether huge pages were asked for
// it (VmFlags "hg") and how much of it the kernel gave as huge pages.
struct Mapping {
  bool asked = false;
  long huge_kb = 0;
};

Mapping mapping_of(const void* address) {
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  Mapping found;
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t lo = 0, hi = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx ", &lo, &hi) == 2 && line.find(':') > line.find(' ')) {
      if (inside) break;  // past the mapping's own lines
      inside = lo <= at && at < hi;
    } else if (inside && line.rfind("AnonHugePages:", 0) == 0) {
      found.huge_kb = std::atol(line.c_str() + 14);
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      found.asked = line.find(" hg") != std::string::npos;
    }
  }
  return found;
}

// What a command does: many small blocks, each touched once. On 4 KB pages 3 MB of them are at
// least 512 faults past whatever earlier tests in this process touched; on the huge pages, a few.
// The kernel may decline huge pages (memory too fragmented to find one): then the range must at
// least have been asked for, and the test cannot say more.
TEST(ProcessMemory, SmallBlocksAfterwardsLieOnHugePages) {
  if (!kGlibcAllocator) GTEST_SKIP() << "glibc's allocator only";
  if (!huge_pages_offered()) GTEST_SKIP() << "this kernel offers no transparent huge pages";
  untangle::keep_freed_memory();
  constexpr size_t kSmall = 96, kTotal = 3 << 20;
  std::vector<char*> blocks;
  blocks.reserve(kTotal / kSmall);
  const long before = minor_faults();
  for (size_t n = 0; n < kTotal / kSmall; ++n) {
    blocks.push_back(static_cast<char*>(std::malloc(kSmall)));
    ASSERT_NE(blocks.back(), nullptr);
    blocks.back()[0] = 1;
  }
  const long faults = minor_faults() - before;
  // The last block: the first few may reuse small chunks freed before the test, below the range.
  const Mapping heap = mapping_of(blocks.back());
  for (char* b : blocks) std::free(b);
  EXPECT_TRUE(heap.asked) << "the heap holding the blocks was not asked onto huge pages";
  if (faults >= 64 && heap.asked && heap.huge_kb == 0) GTEST_SKIP() << "the kernel gave no huge page";
  EXPECT_LT(faults, 64) << faults << " page faults for " << kTotal / kSmall << " blocks of " << kSmall << " bytes";
}

}  // namespace
