// SPDX-License-Identifier: BSD-3-Clause
// The sizes of the blocks of joints: the calling thread's pace against the others', the
// bounds that follow from it, and the handing out of the blocks, each once.
#include "ThreadPace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace
{

// Work added by a thread other than the caller.
void AddFromAnotherThread(jitter::ThreadPace& pace, std::size_t work, double seconds)
{
  std::thread other([&] { pace.Add(work, seconds); });
  other.join();
}

// The calling thread's share once it did `work` in `seconds` and another thread
// `otherWork` in `otherSeconds` (nothing added for a side without work).
double ShareAfter(
  std::size_t work, double seconds, std::size_t otherWork, double otherSeconds, std::size_t threads)
{
  jitter::ThreadPace pace;
  if (work > 0)
  {
    pace.Add(work, seconds);
  }
  if (otherWork > 0)
  {
    AddFromAnotherThread(pace, otherWork, otherSeconds);
  }
  return pace.CallerShare(threads);
}

TEST(ThreadPace, TheCallersShareIsItsRateAgainstTheOthers)
{
  jitter::ThreadPace pace;
  pace.Add(50, 0.5);
  pace.Add(50, 0.5); // 100 a second
  AddFromAnotherThread(pace, 30, 0.5);
  AddFromAnotherThread(pace, 30, 0.5); // 60 a second
  EXPECT_NEAR(pace.CallerShare(2), 100.0 / 160.0, 1e-9);
  // Three threads: the others' rate counts twice.
  EXPECT_NEAR(pace.CallerShare(3), 100.0 / 220.0, 1e-9);
}

TEST(ThreadPace, EqualPacesGiveEqualShares)
{
  jitter::ThreadPace pace;
  pace.Add(40, 0.2);
  AddFromAnotherThread(pace, 80, 0.4);
  EXPECT_NEAR(pace.CallerShare(2), 0.5, 1e-9);
  EXPECT_NEAR(pace.CallerShare(4), 0.25, 1e-9);
}

TEST(ThreadPace, WithoutWorkOnEitherSideTheShareIsEqual)
{
  EXPECT_DOUBLE_EQ(ShareAfter(0, 0.0, 0, 0.0, 2), 0.5);
  EXPECT_DOUBLE_EQ(ShareAfter(100, 1.0, 0, 0.0, 2), 0.5);
  EXPECT_DOUBLE_EQ(ShareAfter(0, 0.0, 100, 1.0, 4), 0.25);
  EXPECT_DOUBLE_EQ(ShareAfter(100, 0.0, 100, 1.0, 2), 0.5); // no time measured
  EXPECT_DOUBLE_EQ(ShareAfter(100, 1.0, 100, 1.0, 1), 1.0);
}

TEST(ThreadPace, TheShareStaysWithinHalfAndOneAndAHalfEqualShares)
{
  EXPECT_DOUBLE_EQ(ShareAfter(1000, 1.0, 10, 1.0, 2), 0.75);
  EXPECT_DOUBLE_EQ(ShareAfter(10, 1.0, 1000, 1.0, 2), 0.25);
  EXPECT_DOUBLE_EQ(ShareAfter(10, 1.0, 1000, 1.0, 4), 0.125);
}

// Every joint in exactly one block, in order, each block at least a joint wide.
void ExpectAPartition(const std::vector<std::size_t>& bounds, std::size_t joints)
{
  ASSERT_GE(bounds.size(), 2u);
  EXPECT_EQ(bounds.front(), 0u);
  EXPECT_EQ(bounds.back(), joints);
  for (std::size_t b = 0; b + 1 < bounds.size(); ++b)
  {
    EXPECT_LT(bounds[b], bounds[b + 1]) << "block " << b;
  }
}

TEST(BlockBounds, AnEqualShareSplitsAsEqually)
{
  EXPECT_EQ(jitter::BlockBounds(64, 2, 0.5), (std::vector<std::size_t>{ 0, 32, 64 }));
  EXPECT_EQ(jitter::BlockBounds(21, 2, 0.5), (std::vector<std::size_t>{ 0, 11, 21 }));
  EXPECT_EQ(jitter::BlockBounds(64, 4, 0.25), (std::vector<std::size_t>{ 0, 16, 32, 48, 64 }));
}

TEST(BlockBounds, TheFirstBlockHasItsShareAndTheOthersTheRestEqually)
{
  // A calling thread at 1 / 0.6 the other's pace: 62.5% of 64 joints.
  EXPECT_EQ(jitter::BlockBounds(64, 2, 0.625), (std::vector<std::size_t>{ 0, 40, 64 }));
  EXPECT_EQ(jitter::BlockBounds(64, 3, 0.25), (std::vector<std::size_t>{ 0, 16, 40, 64 }));
  for (const std::size_t joints : { 1u, 2u, 3u, 7u, 20u, 64u, 301u })
  {
    for (const std::size_t blocks : { 1u, 2u, 3u, 8u })
    {
      for (const double share : { 0.0, 0.1, 0.5, 0.9, 1.0 })
      {
        SCOPED_TRACE(
          testing::Message() << joints << " joints, " << blocks << " blocks, share " << share);
        const std::vector<std::size_t> bounds = jitter::BlockBounds(joints, blocks, share);
        EXPECT_EQ(bounds.size(), std::min(blocks, joints) + 1);
        ExpectAPartition(bounds, joints);
      }
    }
  }
}

TEST(BlockBounds, NoJointsMakeOneEmptyBlock)
{
  EXPECT_EQ(jitter::BlockBounds(0, 2, 0.5), (std::vector<std::size_t>{ 0, 0 }));
}

TEST(BlockHandout, TheCallerTakesTheFirstBlockThenTheOthersInOrder)
{
  jitter::BlockHandout handout(3);
  std::size_t fromOther = 99;
  std::thread other([&] { fromOther = handout.Take(); });
  other.join();
  EXPECT_EQ(fromOther, 1u);
  EXPECT_EQ(handout.Take(), 0u);
  EXPECT_EQ(handout.Take(), 2u);
  EXPECT_EQ(handout.Take(), 3u); // none left
  EXPECT_FALSE(handout.TakeFirstIfLeft());
}

TEST(BlockHandout, TheFirstBlockIsLeftForTheCallerWhenTheOthersTookEveryPiece)
{
  jitter::BlockHandout handout(2);
  std::vector<std::size_t> taken;
  std::thread other(
    [&]
    {
      taken.push_back(handout.Take());
      taken.push_back(handout.Take());
      taken.push_back(handout.TakeFirstIfLeft() ? 0 : 2); // not the caller's to ask, but once
    });
  other.join();
  EXPECT_EQ(taken, (std::vector<std::size_t>{ 1, 2, 0 }));
  EXPECT_FALSE(handout.TakeFirstIfLeft()); // taken once only
  jitter::BlockHandout untouched(2);
  EXPECT_TRUE(untouched.TakeFirstIfLeft());
  EXPECT_EQ(untouched.Take(), 1u); // the caller, then, goes on with the others
  EXPECT_FALSE(jitter::BlockHandout(0).TakeFirstIfLeft());
}

TEST(BlockHandout, ManyThreadsTakeEveryBlockOnce)
{
  constexpr std::size_t Blocks = 64;
  jitter::BlockHandout handout(Blocks);
  std::vector<std::atomic<int>> times(Blocks);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
  {
    threads.emplace_back(
      [&]
      {
        for (std::size_t b = handout.Take(); b < Blocks; b = handout.Take())
        {
          ++times[b];
        }
      });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  // The first was for the calling thread, which did not ask: left for it after the round.
  EXPECT_TRUE(handout.TakeFirstIfLeft());
  ++times[0];
  for (std::size_t b = 0; b < Blocks; ++b)
  {
    EXPECT_EQ(times[b].load(), 1) << "block " << b;
  }
  EXPECT_EQ(handout.Take(), Blocks);
}

} // namespace
