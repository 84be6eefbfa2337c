// SPDX-License-Identifier: BSD-3-Clause
// The heap of a program that owns its process (jitter-correct), in huge pages. A first touch
// of a 4 KB page costs about 8 us on a virtual machine, and a pipeline allocates many
// buffers of a few hundred kilobytes to a few megabytes that are touched once: VTK copies
// the time steps into a new vector at each hop (six copies of 576 KB for a 10-minute
// recording at 120 Hz), the reader grows its timestamps, the filter sizes its per-sample
// bytes. glibc maps each of those above its threshold on its own, in fresh 4 KB pages, and
// unmaps it when freed. Here they come from the heap instead, whose first part is advised to
// transparent huge pages and is kept when freed: one fault per 2 MB, and memory used again.
// A library never calls this: how its process allocates is the program's choice.
#ifndef JitterHeapPages_h
#define JitterHeapPages_h

#include <cstddef>

namespace jitter
{

// Allocations up to this size come from the heap once UseHugePagesForTheHeap() is called;
// larger ones are mapped on their own unless the heap has the room free at its top (and
// are advised to huge pages by their owners, HugePages.h).
constexpr std::size_t HeapServesUpTo = std::size_t(32) << 20;

// The part of the heap advised to huge pages; empty when nothing was done.
struct HeapRange
{
  char* First = nullptr;
  char* End = nullptr;
};

// Call first thing in main(), before any thread starts: allocations up to HeapServesUpTo
// then come from the heap, which is grown at once by about 64 MB of address space (not of
// memory: pages are given as they are touched) advised to huge pages, and freed memory
// stays in the heap for the next allocations. Does nothing where the C library is not
// glibc, or where malloc is not glibc's own (a sanitizer's, valgrind's): the range returned
// is then empty. The system's transparent huge page setting still decides (never: 4 KB
// pages as before).
HeapRange UseHugePagesForTheHeap();

} // namespace jitter

#endif
