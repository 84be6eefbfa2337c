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

} // namespace jitter

#endif
