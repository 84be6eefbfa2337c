// SPDX-License-Identifier: BSD-3-Clause
#include "SmpBlocks.h"

#include "Blocks.h"
#include "SmpThreads.h"

namespace jitter
{

void RunFormatBlocksWithSmpTools()
{
  SetBlockRunner(&RunOnSmpThreads);
}

} // namespace jitter
