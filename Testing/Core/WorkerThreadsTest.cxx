// SPDX-License-Identifier: BSD-3-Clause
// Threads kept between rounds of pieces (WorkerThreads.h): every piece once, pieces really
// at once, the same threads from round to round, and the cases that run on the calling
// thread alone (one thread asked for, a round asked for from a piece, a second caller, a
// forked child), a piece that throws.
#include "WorkerThreads.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace
{

using Clock = std::chrono::steady_clock;

// Waits until `count` reaches `wanted`, for 10 s at most; whether it did.
bool AwaitCount(const std::atomic<int>& count, int wanted)
{
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (count.load() < wanted)
  {
    if (Clock::now() > until)
    {
      return false;
    }
    std::this_thread::yield();
  }
  return true;
}

TEST(WorkerThreads, EveryPieceRunsOnce)
{
  jitter::WorkerThreads threads;
  for (int wanted : { 1, 2, 3, 8 })
  {
    for (std::size_t pieces :
      { std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(7), std::size_t(1000) })
    {
      std::vector<std::atomic<int>> runs(pieces);
      threads.Run(
        pieces, [&](std::size_t p) { runs[p].fetch_add(1); }, wanted);
      for (std::size_t p = 0; p < pieces; ++p)
      {
        ASSERT_EQ(runs[p].load(), 1)
          << "piece " << p << " of " << pieces << ", " << wanted << " threads";
      }
    }
  }
}

TEST(WorkerThreads, PiecesRunAtOnceOnThreadsKeptBetweenRounds)
{
  jitter::WorkerThreads threads;
  std::set<std::thread::id> firstRound;
  for (int round = 0; round < 3; ++round)
  {
    // Each of the two pieces waits for the other to have begun: only two threads at once
    // finish them.
    std::atomic<int> begun{ 0 };
    std::atomic<bool> bothRan{ true };
    std::mutex mutex;
    std::set<std::thread::id> ids;
    threads.Run(
      2,
      [&](std::size_t)
      {
        {
          const std::lock_guard<std::mutex> lock(mutex);
          ids.insert(std::this_thread::get_id());
        }
        begun.fetch_add(1);
        if (!AwaitCount(begun, 2))
        {
          bothRan = false;
        }
      },
      2);
    ASSERT_TRUE(bothRan) << "round " << round;
    ASSERT_EQ(ids.size(), 2u);
    EXPECT_EQ(ids.count(std::this_thread::get_id()), 1u); // the caller works too
    EXPECT_EQ(threads.Waiting(), 1u);
    if (round == 0)
    {
      firstRound = ids;
    }
    else
    {
      EXPECT_EQ(ids, firstRound) << "round " << round << " ran on other threads";
    }
  }
}

TEST(WorkerThreads, OneThreadAskedForRunsOnTheCaller)
{
  jitter::WorkerThreads threads;
  std::set<std::thread::id> ids;
  threads.Run(
    50, [&](std::size_t) { ids.insert(std::this_thread::get_id()); }, 1);
  EXPECT_EQ(ids, std::set<std::thread::id>{ std::this_thread::get_id() });
  EXPECT_EQ(threads.Waiting(), 0u);
}

TEST(WorkerThreads, ARoundFromInsideAPieceRunsThere)
{
  jitter::WorkerThreads threads;
  std::atomic<int> inner{ 0 };
  std::atomic<bool> sameThread{ true };
  threads.Run(
    4,
    [&](std::size_t)
    {
      const std::thread::id outer = std::this_thread::get_id();
      threads.Run(
        10,
        [&](std::size_t)
        {
          inner.fetch_add(1);
          if (std::this_thread::get_id() != outer)
          {
            sameThread = false;
          }
        },
        2);
    },
    2);
  EXPECT_EQ(inner.load(), 40);
  EXPECT_TRUE(sameThread);
}

TEST(WorkerThreads, TwoCallersAtOnceEachGetTheirPiecesDone)
{
  jitter::WorkerThreads threads;
  constexpr std::size_t Pieces = 2000;
  std::vector<std::atomic<int>> runs(2 * Pieces);
  auto caller = [&](std::size_t offset)
  {
    for (int round = 0; round < 50; ++round)
    {
      threads.Run(
        Pieces, [&](std::size_t p) { runs[offset + p].fetch_add(1); }, 2);
    }
  };
  std::thread first(caller, 0);
  std::thread second(caller, Pieces);
  first.join();
  second.join();
  for (std::size_t p = 0; p < 2 * Pieces; ++p)
  {
    ASSERT_EQ(runs[p].load(), 50) << "piece " << p;
  }
}

TEST(WorkerThreads, AThrowingPieceStopsTheRoundAndThrowsToTheCaller)
{
  jitter::WorkerThreads threads;
  constexpr std::size_t Pieces = 20000;
  std::atomic<int> ran{ 0 };
  std::atomic<bool> throwing{ false };
  // Once piece 10 throws, every piece takes a millisecond: the 20 s the rest would take
  // if they were not dropped is far longer than the throw takes to be caught, however slow
  // the build (a sanitizer's unwinding takes milliseconds).
  EXPECT_THROW(threads.Run(
                 Pieces,
                 [&](std::size_t p)
                 {
                   ran.fetch_add(1);
                   if (p == 10)
                   {
                     throwing = true;
                     throw std::runtime_error("piece 10");
                   }
                   if (throwing)
                   {
                     std::this_thread::sleep_for(std::chrono::milliseconds(1));
                   }
                 },
                 2),
    std::runtime_error);
  EXPECT_GE(ran.load(), 11);
  EXPECT_LT(ran.load(), 1000); // the pieces not begun by then were dropped
  // The threads serve the next round.
  std::atomic<int> next{ 0 };
  threads.Run(
    100, [&](std::size_t) { next.fetch_add(1); }, 2);
  EXPECT_EQ(next.load(), 100);
}

TEST(WorkerThreads, AForkedChildRunsItsPiecesItself)
{
  jitter::WorkerThreads threads;
  std::atomic<int> before{ 0 };
  threads.Run(
    10, [&](std::size_t) { before.fetch_add(1); }, 2);
  ASSERT_EQ(threads.Waiting(), 1u);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    // The helper thread is not in the child: waiting for it would never end.
    std::atomic<int> runs{ 0 };
    threads.Run(
      10, [&](std::size_t) { runs.fetch_add(1); }, 2);
    ::_exit(runs.load() == 10 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

} // namespace
