// SPDX-License-Identifier: BSD-3-Clause
#include "Events.h"
#include "HugePages.h"

#include <algorithm>
#include <functional>
#include <utility>

namespace jitter
{

namespace
{
// Output positions a piece of a parallel copy or merge: large enough that a piece costs
// far more than handing it out.
constexpr std::size_t EventsAPiece = std::size_t(1) << 15;

// How many of the first `d` events of the merge of `first` and `second` come from `first`
// (the merge takes first's event within a pose before second's): the merge path's split.
std::size_t SplitOfMerge(
  const std::vector<Event>& first, const std::vector<Event>& second, std::size_t d)
{
  std::size_t low = d > second.size() ? d - second.size() : 0;
  std::size_t high = std::min(d, first.size());
  while (low < high)
  {
    const std::size_t i = low + (high - low) / 2;
    // first[i] before second[d - i - 1]: it is among the first d too.
    if (first[i].FirstPose <= second[d - i - 1].FirstPose)
    {
      low = i + 1;
    }
    else
    {
      high = i;
    }
  }
  return low;
}

// Runs pieces on `run`, or one after another without one.
void RunPieces(
  std::size_t pieces, const std::function<void(std::size_t)>& work, const PieceRunner* run)
{
  if (run && pieces > 1)
  {
    (*run)(pieces, work);
    return;
  }
  for (std::size_t p = 0; p < pieces; ++p)
  {
    work(p);
  }
}
} // namespace

void MergeEventRuns(const std::vector<std::vector<Event>>& runs, std::vector<Event>& merged)
{
  MergeEventRuns(runs, merged, nullptr);
}

void MergeEventRuns(const std::vector<std::vector<Event>>& runs, std::vector<Event>& merged,
  const PieceRunner* runner)
{
  std::size_t total = 0;
  std::vector<const std::vector<Event>*> full; // the runs with events, in their order
  for (const std::vector<Event>& events : runs)
  {
    total += events.size();
    if (!events.empty())
    {
      full.push_back(&events);
    }
  }
  if (merged.capacity() < total)
  {
    std::vector<Event>().swap(merged);
    merged.reserve(total);
    AdviseHugePages(merged.data(), total * sizeof(Event));
  }
  if (full.size() == 1 || full.size() == 2)
  {
    // Written in place, in pieces that may run at once: what the list held before is
    // overwritten, only the rows it lacked are made first.
    merged.resize(total);
    const std::vector<Event>& first = *full[0];
    static const std::vector<Event> none;
    const std::vector<Event>& second = full.size() == 2 ? *full[1] : none;
    RunPieces((total + EventsAPiece - 1) / EventsAPiece,
      [&](std::size_t piece)
      {
        const std::size_t from = piece * EventsAPiece;
        const std::size_t to = std::min(total, from + EventsAPiece);
        std::size_t i = SplitOfMerge(first, second, from);
        std::size_t k = from - i;
        // One block of joints a thread on two threads: a plain merge, the first run's
        // event first within a pose.
        for (std::size_t d = from; d < to; ++d)
        {
          const bool fromSecond =
            i == first.size() || (k < second.size() && second[k].FirstPose < first[i].FirstPose);
          merged[d] = fromSecond ? second[k++] : first[i++];
        }
      },
      runner);
    return;
  }
  merged.clear();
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
