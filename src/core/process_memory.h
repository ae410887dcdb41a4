#pragma once
// How Untangle's programs ask the C library's allocator to treat freed memory: big blocks (a glTF
// file's bytes, the packed mesh buffer, a file being written) come from the heap, and freed memory
// stays with the process for its next use. By default glibc maps each block over 128 KB afresh and
// unmaps it when freed, and returns the heap's free top to the kernel: every page mapped again is
// a page fault, 11.7 us each on the project's VM (a C loop touching fresh pages). In one process
// writing the bench motions again and again, the write went from 4.3 to 1.0-2.6 ms with this.
// Called first thing in main; elsewhere (other C libraries, sanitizers) it does nothing.
#include <cstdlib>  // first: it defines __GLIBC__ on glibc systems
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace untangle {

// glibc's largest mmap threshold on 64-bit systems: blocks below it come from the heap.
constexpr int kHeapBlockBytes = 32 << 20;
// Free memory at the heap's top the process keeps instead of returning it.
constexpr int kKeptFreeBytes = 64 << 20;

inline void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, kHeapBlockBytes);
  mallopt(M_TRIM_THRESHOLD, kKeptFreeBytes);
#endif
}

}  // namespace untangle
