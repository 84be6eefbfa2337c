// SPDX-License-Identifier: BSD-3-Clause
#include "HugePages.h"

#include "OwningProcess.h"

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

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

void PopulatePagesInPieces(const void* data, std::size_t bytes, const PieceRunner& run)
{
  constexpr std::uintptr_t Piece = 2 * HugePageBytes;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t end = begin + bytes;
  const std::uintptr_t firstBoundary = (begin / Piece + 1) * Piece;
  const std::size_t pieces =
    bytes == 0 ? 0 : 1 + (end > firstBoundary ? (end - firstBoundary + Piece - 1) / Piece : 0);
  run(pieces,
    [&](std::size_t p)
    {
      const std::uintptr_t from = p == 0 ? begin : firstBoundary + (p - 1) * Piece;
      const std::uintptr_t to = std::min(end, p == 0 ? firstBoundary : from + Piece);
      if (to > from)
      {
        PopulatePages(reinterpret_cast<const void*>(from), to - from);
      }
    });
}

namespace
{
constexpr std::size_t MappedFrom = std::size_t(1) << 20;

#if defined(__linux__)
// Mappings of released buffers, kept for the next buffers to come: their pages are there
// already, while every page of a new mapping is cleared by the kernel when it is first
// touched, at about 1 GB/s on a virtual machine. A reader's buffers become the writer's
// that way. A few of them only, and none too large, so that little is held for nothing.
class KeptMappings
{
public:
  static constexpr std::size_t MostKept = 4;
  static constexpr std::size_t MostBytes = std::size_t(64) << 20;

  // A kept mapping of at least `bytes` and at most twice that, the smallest; null if none.
  char* Take(std::size_t bytes, std::size_t& mapped)
  {
    if (!this->Owner.Claim())
    {
      return nullptr; // the kept ones are the parent's (OwningProcess.h)
    }
    const std::lock_guard<std::mutex> lock(this->Mutex);
    auto best = this->Kept.end();
    for (auto k = this->Kept.begin(); k != this->Kept.end(); ++k)
    {
      if (k->Bytes >= bytes && k->Bytes / 2 <= bytes &&
          (best == this->Kept.end() || k->Bytes < best->Bytes))
      {
        best = k;
      }
    }
    if (best == this->Kept.end())
    {
      return nullptr;
    }
    char* const data = best->Data;
    mapped = best->Bytes;
    this->Total -= best->Bytes;
    this->Kept.erase(best);
    return data;
  }

  // Keeps the mapping, or returns false when there is no room for it.
  bool Keep(char* data, std::size_t bytes)
  {
    if (!this->Owner.Claim())
    {
      return false;
    }
    const std::lock_guard<std::mutex> lock(this->Mutex);
    if (this->Kept.size() >= MostKept || this->Total + bytes > MostBytes)
    {
      return false;
    }
    this->Kept.push_back({ data, bytes });
    this->Total += bytes;
    return true;
  }

  std::size_t Bytes()
  {
    if (!this->Owner.Claim())
    {
      return 0;
    }
    const std::lock_guard<std::mutex> lock(this->Mutex);
    return this->Total;
  }

  void Release()
  {
    if (!this->Owner.Claim())
    {
      return;
    }
    const std::lock_guard<std::mutex> lock(this->Mutex);
    for (const Mapping& mapping : this->Kept)
    {
      ::munmap(mapping.Data, mapping.Bytes);
    }
    this->Kept.clear();
    this->Total = 0;
  }

private:
  struct Mapping
  {
    char* Data;
    std::size_t Bytes;
  };
  std::mutex Mutex;
  OwningProcess Owner; // a fork may copy the mutex held by another thread
  std::vector<Mapping> Kept;
  std::size_t Total = 0;
};

// Never destroyed: buffers may be released while the program ends.
KeptMappings& Kept()
{
  static KeptMappings* const kept = new KeptMappings;
  return *kept;
}
#endif
}

std::size_t KeptPageBufferBytes()
{
#if defined(__linux__)
  return Kept().Bytes();
#else
  return 0;
#endif
}

void ReleaseKeptPageBuffers()
{
#if defined(__linux__)
  Kept().Release();
#endif
}

PageBuffer::PageBuffer(std::size_t bytes)
  : Bytes(bytes)
{
#if defined(__linux__)
  if (bytes >= MappedFrom)
  {
    const std::size_t rounded = (bytes + HugePageBytes - 1) / HugePageBytes * HugePageBytes;
    std::size_t kept = 0;
    if (char* const data = Kept().Take(rounded, kept))
    {
      this->Data = data;
      this->Mapped = kept;
      return;
    }
    // Mapped with a huge page to spare, then trimmed to whole huge pages on both sides.
    void* mapped = ::mmap(
      nullptr, rounded + HugePageBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED)
    {
      throw std::bad_alloc();
    }
    const auto start = reinterpret_cast<std::uintptr_t>(mapped);
    const std::uintptr_t aligned = (start + HugePageBytes - 1) / HugePageBytes * HugePageBytes;
    if (aligned > start)
    {
      ::munmap(mapped, aligned - start);
    }
    const std::uintptr_t tail = start + rounded + HugePageBytes - (aligned + rounded);
    if (tail > 0)
    {
      ::munmap(reinterpret_cast<void*>(aligned + rounded), tail);
    }
    this->Data = reinterpret_cast<char*>(aligned);
    this->Mapped = rounded;
#if defined(MADV_HUGEPAGE)
    ::madvise(this->Data, rounded, MADV_HUGEPAGE);
#endif
    return;
  }
#endif
  this->Data = bytes > 0 ? new char[bytes] : nullptr;
}

PageBuffer::~PageBuffer()
{
  this->Release();
}

PageBuffer::PageBuffer(PageBuffer&& other) noexcept
  : Data(std::exchange(other.Data, nullptr))
  , Bytes(std::exchange(other.Bytes, 0))
  , Mapped(std::exchange(other.Mapped, 0))
{
}

PageBuffer& PageBuffer::operator=(PageBuffer&& other) noexcept
{
  if (this != &other)
  {
    this->Release();
    this->Data = std::exchange(other.Data, nullptr);
    this->Bytes = std::exchange(other.Bytes, 0);
    this->Mapped = std::exchange(other.Mapped, 0);
  }
  return *this;
}

void PageBuffer::Release()
{
#if defined(__linux__)
  if (this->Mapped > 0)
  {
    if (!Kept().Keep(this->Data, this->Mapped))
    {
      ::munmap(this->Data, this->Mapped);
    }
    this->Data = nullptr;
    return;
  }
#endif
  delete[] this->Data;
  this->Data = nullptr;
}

} // namespace jitter
