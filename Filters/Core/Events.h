// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterEvents_h
#define JitterEvents_h

#include "HugePages.h"
#include "JitterTypes.h"

#include <cstddef>
#include <vector>

namespace jitter
{

// One detected event of one joint: the poses it covers (those corrected, held or left),
// and the fastest movement of the input across it.
struct Event
{
  std::size_t Joint = 0;
  Label Type = Label::None; // Twitch, Jump, Held or Detected
  std::size_t FirstPose = 0;
  std::size_t LastPose = 0;
  double PeakSpeed = 0.0; // m/s
};

// The events of disjoint blocks of joints, each block's in pose then joint order (as a
// correction run lists them), merged into one list in pose then joint order. `runs` are
// given in the order of their joints (threads' blocks sorted by first joint, processes'
// in rank order): a stable merge by pose then keeps the joint order within a pose. In
// O(events x log runs), where sorting the concatenation would be O(events x log events).
std::vector<Event> MergeEventRuns(const std::vector<std::vector<Event>>& runs);
// The same into `merged`, whose memory is used again when it has room (a property change
// lists about as many events as the last correction).
void MergeEventRuns(const std::vector<std::vector<Event>>& runs, std::vector<Event>& merged);
// The same, one or two runs merged in pieces that `run` may run at once (the events of one
// block of joints a thread, on two threads); more runs are merged on the calling thread.
void MergeEventRuns(
  const std::vector<std::vector<Event>>& runs, std::vector<Event>& merged, const PieceRunner* run);

} // namespace jitter

#endif
