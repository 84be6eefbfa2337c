// SPDX-License-Identifier: BSD-3-Clause
#include "SmpBlocks.h"

#include "Blocks.h"
#include "vtkSMPTools.h"

namespace jitter
{
namespace
{
void RunOnSmpThreads(std::size_t blocks, const std::function<void(std::size_t)>& work)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(blocks), 1,
    [&work](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        work(static_cast<std::size_t>(b));
      }
    });
}
} // namespace

void RunFormatBlocksWithSmpTools()
{
  SetBlockRunner(&RunOnSmpThreads);
}

} // namespace jitter
