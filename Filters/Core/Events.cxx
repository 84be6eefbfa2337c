// SPDX-License-Identifier: BSD-3-Clause
#include "Events.h"
#include "HugePages.h"

#include <algorithm>
#include <utility>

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
  AdviseHugePages(merged.data(), total * sizeof(Event));
  // The next event of each run that has one, in a heap ordered by pose, then by run: the
  // earlier run (the lower joints) first within a pose. O(events x log runs): a correction
  // makes a run per block of joints, possibly one per joint.
  using Head = std::pair<std::size_t, std::size_t>; // (pose, run)
  std::vector<Head> heads;
  heads.reserve(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    if (!runs[r].empty())
    {
      heads.emplace_back(runs[r].front().FirstPose, r);
    }
  }
  const auto later = [](const Head& a, const Head& b) { return a > b; };
  std::make_heap(heads.begin(), heads.end(), later);
  std::vector<std::size_t> next(runs.size(), 0);
  while (!heads.empty())
  {
    std::pop_heap(heads.begin(), heads.end(), later);
    const std::size_t r = heads.back().second;
    const std::vector<Event>& run = runs[r];
    // The run's events at this pose, and on while it stays the earliest.
    const std::size_t pose = heads.back().first;
    do
    {
      merged.push_back(run[next[r]++]);
    } while (next[r] < run.size() && run[next[r]].FirstPose == pose);
    if (next[r] < run.size())
    {
      heads.back() = Head(run[next[r]].FirstPose, r);
      std::push_heap(heads.begin(), heads.end(), later);
    }
    else
    {
      heads.pop_back();
    }
  }
  return merged;
}

} // namespace jitter
