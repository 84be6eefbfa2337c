// SPDX-License-Identifier: BSD-3-Clause
// A program's heap in huge pages (HeapPages.h): buffers of a few megabytes come from the
// advised part of the heap, which the kernel then gives in 2 MB pages as its
// transparent-huge-page setting allows, and come from there again once freed. Each test is
// a process of its own (ctest), so the change to malloc stays within it.
#include "HeapPages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

extern char end; // the end of the program's data: glibc's heap lies between it and the break

namespace
{

// Whether `p` is in the brk heap, where glibc's own malloc puts small blocks (a sanitizer's
// or valgrind's malloc puts them elsewhere).
bool InBrkHeap(const void* p)
{
  const auto* at = static_cast<const char*>(p);
  return at >= &end && at < static_cast<const char*>(::sbrk(0));
}

bool Inside(const jitter::HeapRange& range, const void* p, std::size_t bytes)
{
  const auto* at = static_cast<const char*>(p);
  return at >= range.First && at + bytes <= range.End;
}

// The THPeligible value /proc/self/smaps gives the mapping holding `p`; -1 if none.
int HugePageEligible(const void* p)
{
  std::ifstream smaps("/proc/self/smaps");
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool holding = false;
  while (std::getline(smaps, line))
  {
    std::uintptr_t first = 0;
    std::uintptr_t last = 0;
    char dash = 0;
    std::istringstream words(line);
    if (line.find(':') > line.find(' ') && (words >> std::hex >> first >> dash >> last) &&
        dash == '-')
    {
      holding = address >= first && address < last; // a mapping's first line
    }
    else if (holding && line.rfind("THPeligible:", 0) == 0)
    {
      return std::stoi(line.substr(12));
    }
  }
  return -1;
}

// Whether the system gives huge pages to a mapping advised so: "always" or "madvise".
bool HugePagesOnAdvice()
{
  std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text;
  std::getline(setting, text);
  return text.find("[always]") != std::string::npos || text.find("[madvise]") != std::string::npos;
}

TEST(HeapPages, BuffersOfMegabytesComeFromTheAdvisedHeap)
{
  void* small = std::malloc(1000);
  const bool glibcHeap = InBrkHeap(small);
  std::free(small);

  const jitter::HeapRange advised = jitter::UseHugePagesForTheHeap();
  if (!glibcHeap)
  {
    // Another malloc (a sanitizer's, valgrind's): nothing is changed.
    EXPECT_EQ(advised.First, nullptr);
    EXPECT_EQ(advised.End, advised.First);
    return;
  }
  ASSERT_NE(advised.First, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(advised.First) % (std::uintptr_t(2) << 20), 0u);
  EXPECT_GE(advised.End - advised.First, std::ptrdiff_t(32) << 20);

  // A buffer of 4 MB, which glibc would map on its own, is in the advised part of the heap.
  constexpr std::size_t Bytes = std::size_t(4) << 20;
  auto* buffer = static_cast<char*>(std::malloc(Bytes));
  ASSERT_NE(buffer, nullptr);
  EXPECT_TRUE(Inside(advised, buffer, Bytes));
  buffer[0] = 1;
  buffer[Bytes - 1] = 2;
  EXPECT_EQ(HugePageEligible(buffer + Bytes / 2), HugePagesOnAdvice() ? 1 : 0);
  std::free(buffer);

  // Freed, its memory serves the next buffer: still the advised part, not a new mapping.
  auto* again = static_cast<char*>(std::malloc(Bytes));
  ASSERT_NE(again, nullptr);
  EXPECT_TRUE(Inside(advised, again, Bytes));
  std::free(again);
}

} // namespace
