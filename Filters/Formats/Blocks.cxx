// SPDX-License-Identifier: BSD-3-Clause
#include "Blocks.h"

#include "HugePages.h"

#include <algorithm>
#include <atomic>
#include <cstdint>

namespace jitter
{
namespace
{
std::atomic<BlockRunner> Runner{ nullptr };
}

void SetBlockRunner(BlockRunner runner)
{
  Runner.store(runner);
}

void RunBlocks(std::size_t blocks, const std::function<void(std::size_t)>& work)
{
  const BlockRunner runner = Runner.load();
  if (runner && blocks > 1)
  {
    runner(blocks, work);
    return;
  }
  for (std::size_t b = 0; b < blocks; ++b)
  {
    work(b);
  }
}

void PopulatePagesInBlocks(const void* data, std::size_t bytes)
{
  // Pieces that begin at huge-page boundaries, so that no huge page is cleared by two
  // threads; small enough for every thread to have some.
  constexpr std::uintptr_t Piece = 2 * HugePageBytes;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t end = begin + bytes;
  const std::uintptr_t firstBoundary = (begin / Piece + 1) * Piece;
  const std::size_t pieces =
    bytes == 0 ? 0 : 1 + (end > firstBoundary ? (end - firstBoundary + Piece - 1) / Piece : 0);
  RunBlocks(pieces,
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

} // namespace jitter
