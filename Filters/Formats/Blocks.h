// SPDX-License-Identifier: BSD-3-Clause
// How the formats library runs independent blocks of work (the lines of a long table,
// parsed or formatted): one after the other, unless the program says how to run them at
// once. The VTK classes give VTK's SMP tools, so that their backend and thread count
// apply; the results never depend on how the blocks were run.
#ifndef JitterBlocks_h
#define JitterBlocks_h

#include <cstddef>
#include <functional>

namespace jitter
{

// Runs work(b) for every block b in [0, blocks), in any order, perhaps several at once,
// and returns when all are done. A block's work must not throw.
using BlockRunner = void (*)(std::size_t blocks, const std::function<void(std::size_t)>& work);

// The runner RunBlocks uses from now on; null for one block after the other.
void SetBlockRunner(BlockRunner runner);
void RunBlocks(std::size_t blocks, const std::function<void(std::size_t)>& work);

// PopulatePagesInPieces (HugePages.h) run by RunBlocks.
void PopulatePagesInBlocks(const void* data, std::size_t bytes);

} // namespace jitter

#endif
