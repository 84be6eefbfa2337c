// SPDX-License-Identifier: BSD-3-Clause
#include "Events.h"

namespace jitter
{

std::vector<Event> MergeEventRuns(const std::vector<std::vector<Event>>& runs)
{
  std::size_t total = 0;
  for (const std::vector<Event>& run : runs)
  {
    total += run.size();
  }
  std::vector<Event> merged;
  merged.reserve(total);
  std::vector<std::size_t> next(runs.size(), 0);
  while (merged.size() < total)
  {
    std::size_t pick = runs.size();
    for (std::size_t r = 0; r < runs.size(); ++r)
    {
      if (next[r] < runs[r].size() &&
          (pick == runs.size() || runs[r][next[r]].FirstPose < runs[pick][next[pick]].FirstPose))
      {
        pick = r;
      }
    }
    merged.push_back(runs[pick][next[pick]++]);
  }
  return merged;
}

} // namespace jitter
