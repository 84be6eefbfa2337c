// SPDX-License-Identifier: BSD-3-Clause
// Large buffers backed by huge pages where the system gives them on request (Linux's
// transparent huge pages in "madvise" mode): a buffer of hundreds of megabytes then comes
// in a few hundred page faults instead of hundreds of thousands, which are much of the
// time of a first pass over a fresh buffer.
#ifndef JitterHugePages_h
#define JitterHugePages_h

#include <cstddef>
#include <functional>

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

// Runs work(p) for every piece p in [0, pieces), perhaps several at once, and returns when
// all are done: how the caller spreads work over its threads (VTK's SMP tools, ...).
using PieceRunner =
  std::function<void(std::size_t pieces, const std::function<void(std::size_t)>& work)>;

// PopulatePages of a new buffer about to be written, in pieces of 4 MB that begin at
// huge-page boundaries (no huge page is cleared by two threads), run by `run`: the kernel
// clears them on every thread at once. The contents do not change.
void PopulatePagesInPieces(const void* data, std::size_t bytes, const PieceRunner& run);

// Plain bytes, never cleared, for the working buffers that are filled and refilled (a
// file's text as it is read, rows as they are formatted). From a megabyte up they are
// mapped on their own, aligned to whole huge pages and advised as such, so that the kernel
// gives them in 2 MB pages: where every page fault is costly (a virtual machine's, about
// 10 us each here) a buffer of 4 KB pages costs more than what is done in it. A released
// one is kept (four at most, 64 MB in all) for a later buffer of at least half its size,
// which then finds its pages there, with whatever they held.
// The bytes of released PageBuffers kept for later ones.
std::size_t KeptPageBufferBytes();

// Gives the kept ones back to the system.
void ReleaseKeptPageBuffers();

class PageBuffer
{
public:
  PageBuffer() = default;
  // Throws std::bad_alloc when the memory cannot be had.
  explicit PageBuffer(std::size_t bytes);
  ~PageBuffer();
  PageBuffer(PageBuffer&& other) noexcept;
  PageBuffer& operator=(PageBuffer&& other) noexcept;
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;

  char* data() const { return this->Data; }
  std::size_t size() const { return this->Bytes; }

private:
  void Release();

  char* Data = nullptr;
  std::size_t Bytes = 0;
  std::size_t Mapped = 0; // bytes mapped on their own; 0 when from the heap
};

} // namespace jitter

#endif
