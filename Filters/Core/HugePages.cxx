// SPDX-License-Identifier: BSD-3-Clause
#include "HugePages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace jitter
{

void AdviseHugePages(const void* data, std::size_t bytes, char** first, char** end)
{
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t from = (start + HugePageBytes - 1) / HugePageBytes * HugePageBytes;
  std::uintptr_t to = (start + bytes) / HugePageBytes * HugePageBytes;
  if (to < from)
  {
    to = from;
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (to > from)
  {
    ::madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
  }
#endif
  if (first)
  {
    *first = reinterpret_cast<char*>(from);
  }
  if (end)
  {
    *end = reinterpret_cast<char*>(to);
  }
}

void PopulatePages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t Page = 4096;
  const auto start = reinterpret_cast<std::uintptr_t>(data) / Page * Page;
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(data) + bytes;
  if (bytes > 0)
  {
    ::madvise(reinterpret_cast<void*>(start), end - start, MADV_POPULATE_WRITE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

} // namespace jitter
