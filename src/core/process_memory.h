#pragma once
// How Untangle's programs ask the C library's allocator and the kernel to treat the heap. A page
// fault costs 4-12 us on the project's VM (a C loop touching fresh pages), and a short command
// such as `untangle-cli interpolate` touched ~450 fresh heap pages: a quarter of its run.
// - Freed memory stays with the process for its next use. By default glibc maps each block over
//   128 KB afresh and unmaps it when freed, and returns the heap's free top to the kernel. In one
//   process writing the bench motions again and again, the write went from 4.3 to 1.0-2.6 ms.
// - The heap's first kHugeHeapBytes lie on transparent huge pages where the kernel offers them
//   (Debian's default is "madvise": only where a program asks). A 2 MB page is one fault instead
//   of 512: a bench interpolate as a command went from 650 to 132 page faults, 19.5 -> 14.7 ms.
// Called first thing in main; elsewhere (other C libraries, sanitizers) it does nothing.
#include <cstdlib>  // first: it defines __GLIBC__ on glibc systems

#include <cstddef>
#include <cstdint>
#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define UNTANGLE_GLIBC_HEAP 1  // the sanitizers bring their own allocator
#endif
#endif

namespace untangle {

// glibc's largest mmap threshold on 64-bit systems: blocks below it come from the heap.
constexpr int kHeapBlockBytes = 32 << 20;
// Free memory at the heap's top the process keeps instead of returning it.
constexpr int kKeptFreeBytes = 64 << 20;
// The heap a process is likely to use at once: a command's peak is about 2 MB, and only the huge
// pages it touches are its memory.
constexpr std::size_t kHugeHeapBytes = 8 << 20;
// x86-64's and arm64's (4 KB granule) transparent huge page.
constexpr std::uintptr_t kHugePageBytes = 2 << 20;

#if defined(UNTANGLE_GLIBC_HEAP)
namespace detail {

// glibc hands out the heap's top from its low end. A huge page forms only on a 2 MB-aligned range
// the kernel was asked for before any page in it was touched, so: extend the heap by a probe block,
// ask for huge pages from the first aligned address in it, free the probe, and take the unaligned
// lead below that address as a block held for good (never touched, so it is no memory), so that
// later blocks start on the huge pages.
inline void put_heap_on_huge_pages() {
  static void* lead = nullptr;
  if (lead) return;
  char* probe = static_cast<char*>(std::malloc(kHugeHeapBytes + kHugePageBytes));
  if (!probe) return;
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  const std::uintptr_t aligned = (at + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
  madvise(reinterpret_cast<void*>(aligned), kHugeHeapBytes, MADV_HUGEPAGE);  // before the headers below
  std::free(probe);
  // The block's chunk then ends where the probe's began plus its size: at `aligned` (glibc rounds
  // the request plus its 8-byte size field up to 16).
  lead = std::malloc(aligned - at + 8);
}

}  // namespace detail
#endif

inline void keep_freed_memory() {
#if defined(UNTANGLE_GLIBC_HEAP)
  mallopt(M_MMAP_THRESHOLD, kHeapBlockBytes);
  mallopt(M_TRIM_THRESHOLD, kKeptFreeBytes);
  detail::put_heap_on_huge_pages();
#endif
}

}  // namespace untangle
