// SPDX-License-Identifier: BSD-3-Clause
#include "Blocks.h"

#include "HugePages.h"

#include <atomic>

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
  PopulatePagesInPieces(data, bytes, &RunBlocks);
}

} // namespace jitter
