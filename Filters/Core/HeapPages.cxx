// SPDX-License-Identifier: BSD-3-Clause
#include "HeapPages.h"

#include "HugePages.h"

#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

namespace jitter
{

HeapRange UseHugePagesForTheHeap()
{
  HeapRange advised;
#if defined(__GLIBC__)
  // Room added to every growth of the heap: the first growth, below, gives the advised part.
  constexpr std::size_t Pad = std::size_t(32) << 20;
  // What makes the heap grow at once: below the threshold, so that the heap serves it.
  constexpr std::size_t Probe = HeapServesUpTo - (std::size_t(2) << 20);
  if (mallopt(M_MMAP_THRESHOLD, static_cast<int>(HeapServesUpTo)) == 0 ||
      mallopt(M_TRIM_THRESHOLD, 1 << 30) == 0 || mallopt(M_TOP_PAD, static_cast<int>(Pad)) == 0)
  {
    return advised;
  }
  char* const probe = static_cast<char*>(std::malloc(Probe));
  char* const top = static_cast<char*>(::sbrk(0));
  // Only glibc's own heap ends with the probe at its top, below the break (a sanitizer's or
  // valgrind's malloc hands out memory mapped elsewhere, and so would glibc's if the heap
  // could not grow).
  if (probe && top != reinterpret_cast<char*>(-1) && probe < top &&
      static_cast<std::size_t>(top - probe) <= Probe + 2 * Pad)
  {
    // From the huge page the probe starts in: the heap's next blocks start where it did.
    char* const from = probe - reinterpret_cast<std::uintptr_t>(probe) % HugePageBytes;
    AdviseHugePages(from, static_cast<std::size_t>(top - from), &advised.First, &advised.End);
  }
  std::free(probe); // kept in the heap (M_TRIM_THRESHOLD), its pages not touched yet
#endif
  return advised;
}

} // namespace jitter
