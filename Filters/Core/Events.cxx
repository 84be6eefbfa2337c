// SPDX-License-Identifier: BSD-3-Clause
#include "Events.h"
#include "HugePages.h"

#include <algorithm>
#include <utility>

namespace jitter
{

void MergeEventRuns(const std::vector<std::vector<Event>>& runs, std::vector<Event>& merged)
{
  std::size_t total = 0;
  std::vector<const std::vector<Event>*> full; // the runs with events, in their order
  for (const std::vector<Event>& run : runs)
  {
    total += run.size();
    if (!run.empty())
    {
      full.push_back(&run);
    }
  }
  merged.clear();
  if (merged.capacity() < total)
  {
    std::vector<Event>().swap(merged);
    merged.reserve(total);
    AdviseHugePages(merged.data(), total * sizeof(Event));
  }
  if (full.size() == 1)
  {
    merged.insert(merged.end(), full[0]->begin(), full[0]->end());
    return;
  }
  if (full.size() == 2)
  {
    // One block of joints a thread on two threads: a plain merge, the first run's event
    // first within a pose.
    const std::vector<Event>& first = *full[0];
    const std::vector<Event>& second = *full[1];
    std::size_t i = 0;
    std::size_t k = 0;
    while (i < first.size() && k < second.size())
    {
      merged.push_back(second[k].FirstPose < first[i].FirstPose ? second[k++] : first[i++]);
    }
    merged.insert(merged.end(), first.begin() + static_cast<std::ptrdiff_t>(i), first.end());
    merged.insert(merged.end(), second.begin() + static_cast<std::ptrdiff_t>(k), second.end());
    return;
  }
  // The next event of each run, in a heap ordered by pose, then by run: the earlier run
  // (the lower joints) first within a pose. O(events x log runs): a correction makes a run
  // per block of joints, possibly one per joint.
  using Head = std::pair<std::size_t, std::size_t>; // (pose, run among `full`)
  std::vector<Head> heads;
  heads.reserve(full.size());
  for (std::size_t r = 0; r < full.size(); ++r)
  {
    heads.emplace_back(full[r]->front().FirstPose, r);
  }
  const auto later = [](const Head& a, const Head& b) { return a > b; };
  std::make_heap(heads.begin(), heads.end(), later);
  std::vector<std::size_t> next(full.size(), 0);
  while (!heads.empty())
  {
    std::pop_heap(heads.begin(), heads.end(), later);
    const std::size_t r = heads.back().second;
    const std::vector<Event>& run = *full[r];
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
}

std::vector<Event> MergeEventRuns(const std::vector<std::vector<Event>>& runs)
{
  std::vector<Event> merged;
  MergeEventRuns(runs, merged);
  return merged;
}

} // namespace jitter
