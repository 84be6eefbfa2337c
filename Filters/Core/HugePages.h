// SPDX-License-Identifier: BSD-3-Clause
// Large buffers backed by huge pages where the system gives them on request (Linux's
// transparent huge pages in "madvise" mode): a buffer of hundreds of megabytes then comes
// in a few hundred page faults instead of hundreds of thousands, which are much of the
// time of a first pass over a fresh buffer.
#ifndef JitterHugePages_h
#define JitterHugePages_h

#include <cstddef>

namespace jitter
{

constexpr std::size_t HugePageBytes = std::size_t(2) << 20;

// Advises the whole huge pages inside [data, data + bytes); nothing elsewhere, or where
// the system has no such advice. Returns the advised range's bounds (equal when none).
void AdviseHugePages(
  const void* data, std::size_t bytes, char** first = nullptr, char** end = nullptr);

// Makes the pages of [data, data + bytes) present and writable now (Linux's
// MADV_POPULATE_WRITE), the kernel clearing them on the calling thread: called from several
// threads on parts of a new buffer, its pages are cleared on every core at once instead of
// one at a time by whichever thread first writes there. The contents do not change;
// nothing happens where the system has no such advice.
void PopulatePages(const void* data, std::size_t bytes);

} // namespace jitter

#endif
