// SPDX-License-Identifier: BSD-3-Clause
#include "ThreadPace.h"

#include <algorithm>
#include <cmath>

namespace jitter
{

ThreadPace::ThreadPace(std::thread::id caller)
  : Caller(caller)
{
}

void ThreadPace::Add(std::size_t work, double seconds)
{
  const auto nanoseconds = static_cast<std::uint64_t>(std::max(0.0, seconds) * 1e9);
  const bool caller = std::this_thread::get_id() == this->Caller;
  (caller ? this->CallerWork : this->OtherWork).fetch_add(work, std::memory_order_relaxed);
  (caller ? this->CallerNanoseconds : this->OtherNanoseconds)
    .fetch_add(nanoseconds, std::memory_order_relaxed);
}

double ThreadPace::CallerShare(std::size_t threads) const
{
  const double equal = 1.0 / static_cast<double>(std::max<std::size_t>(1, threads));
  const auto callerWork = static_cast<double>(this->CallerWork.load());
  const auto callerTime = static_cast<double>(this->CallerNanoseconds.load());
  const auto otherWork = static_cast<double>(this->OtherWork.load());
  const auto otherTime = static_cast<double>(this->OtherNanoseconds.load());
  if (threads < 2 || callerWork == 0 || callerTime == 0 || otherWork == 0 || otherTime == 0)
  {
    return equal;
  }
  // The others' rate is their mean: their work over their time added up.
  const double callerRate = callerWork / callerTime;
  const double otherRate = otherWork / otherTime;
  const double share = callerRate / (callerRate + static_cast<double>(threads - 1) * otherRate);
  return std::clamp(share, 0.5 * equal, 1.5 * equal);
}

BlockHandout::BlockHandout(std::size_t count, std::thread::id caller)
  : Count(count)
  , Caller(caller)
{
}

std::size_t BlockHandout::Take()
{
  if (std::this_thread::get_id() == this->Caller && !this->FirstTaken.exchange(true))
  {
    return 0;
  }
  const std::size_t next = this->NextOther.fetch_add(1);
  return next < this->Count ? next : this->Count;
}

bool BlockHandout::TakeFirstIfLeft()
{
  return this->Count > 0 && !this->FirstTaken.exchange(true);
}

std::vector<std::size_t> BlockBounds(std::size_t joints, std::size_t blocks, double firstShare)
{
  blocks = std::max<std::size_t>(1, std::min(blocks, joints));
  std::vector<std::size_t> bounds(blocks + 1, 0);
  if (joints == 0)
  {
    bounds.assign(2, 0);
    return bounds;
  }
  // The first block: its share rounded, leaving a joint at least to each other block.
  const auto wanted = static_cast<std::size_t>(
    std::llround(std::clamp(firstShare, 0.0, 1.0) * static_cast<double>(joints)));
  const std::size_t first =
    blocks == 1 ? joints : std::clamp<std::size_t>(wanted, 1, joints - (blocks - 1));
  bounds[1] = first;
  const std::size_t rest = joints - first;
  for (std::size_t b = 2; b <= blocks; ++b)
  {
    bounds[b] = first + rest * (b - 1) / (blocks - 1);
  }
  return bounds;
}

} // namespace jitter
