// SPDX-License-Identifier: BSD-3-Clause
// How wide each thread's block of joints is made. The blocks of a correction stay wide (a
// narrow block reads every pose row again for its few joints), so there is one a thread,
// and a thread that runs slower than the others (a virtual machine's core whose host core
// is shared, a laptop's efficiency core) would finish its block last while the others
// wait. The work just before, the poses prepared in ranges handed out as threads come,
// tells how fast the calling thread goes against the others: its block is sized by that.
#ifndef JitterThreadPace_h
#define JitterThreadPace_h

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

namespace jitter
{

// The work done and the time it took, apart for the calling thread and for the others.
class ThreadPace
{
public:
  // `caller`: the thread that will take the first block.
  explicit ThreadPace(std::thread::id caller = std::this_thread::get_id());

  // Called by the thread that did `work` units in `seconds`.
  void Add(std::size_t work, double seconds);

  // The calling thread's fraction of work to be split among `threads` threads: its rate
  // against `threads - 1` times the others' rate. An equal share (1 / threads) when either
  // side did no work; never below half an equal share nor above one and a half.
  double CallerShare(std::size_t threads) const;

private:
  std::thread::id Caller;
  std::atomic<std::uint64_t> CallerWork{ 0 };
  std::atomic<std::uint64_t> CallerNanoseconds{ 0 };
  std::atomic<std::uint64_t> OtherWork{ 0 };
  std::atomic<std::uint64_t> OtherNanoseconds{ 0 };
};

// Hands out blocks 0 to count - 1, each once: the first, sized for the calling thread, to
// it alone (it reports the progress from inside it, and sees a stop there), the others in
// order to whoever asks.
class BlockHandout
{
public:
  explicit BlockHandout(std::size_t count, std::thread::id caller = std::this_thread::get_id());
  // The block the asking thread is to correct; `count` when none is left for it.
  std::size_t Take();
  // For the calling thread once the round is over: whether the first block is still to do
  // (the other threads took every piece of the round), and then its from now on.
  bool TakeFirstIfLeft();

private:
  std::size_t Count;
  std::thread::id Caller;
  std::atomic<bool> FirstTaken{ false };
  std::atomic<std::size_t> NextOther{ 1 };
};

// The bounds of `blocks` blocks of `joints` joints, blocks[b] = [bounds[b], bounds[b + 1]):
// the first has about `firstShare` of the joints, the others share the rest equally; every
// block has at least one joint (blocks <= joints).
std::vector<std::size_t> BlockBounds(std::size_t joints, std::size_t blocks, double firstShare);

} // namespace jitter

#endif
