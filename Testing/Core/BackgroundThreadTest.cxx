// SPDX-License-Identifier: BSD-3-Clause
// The thread kept for tasks beside the caller's work (BackgroundThread.h): tasks run on it
// while the caller goes on, one after another in order, always the same thread; a task's
// result and its exception reach its future; a forked child runs its tasks itself.
#include "BackgroundThread.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace
{

TEST(BackgroundThread, TasksRunInOrderOnOneThreadBesideTheCaller)
{
  jitter::BackgroundThread background;
  std::atomic<bool> callerWentOn{ false };
  // The first task waits for the caller to go on after starting it: it runs elsewhere.
  auto first = background.Start(
    [&]
    {
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (!callerWentOn && std::chrono::steady_clock::now() < until)
      {
        std::this_thread::yield();
      }
      return callerWentOn.load();
    });
  std::vector<int> order;
  std::vector<std::future<std::thread::id>> ids;
  for (int t = 0; t < 20; ++t)
  {
    ids.push_back(background.Start(
      [&order, t]
      {
        order.push_back(t); // one task at a time: no lock needed
        return std::this_thread::get_id();
      }));
  }
  callerWentOn = true;
  EXPECT_TRUE(first.get());
  std::thread::id thread;
  for (auto& id : ids)
  {
    const std::thread::id ran = id.get();
    EXPECT_NE(ran, std::this_thread::get_id());
    if (thread == std::thread::id())
    {
      thread = ran;
    }
    EXPECT_EQ(ran, thread);
  }
  std::vector<int> expected(20);
  for (int t = 0; t < 20; ++t)
  {
    expected[t] = t;
  }
  EXPECT_EQ(order, expected);
}

TEST(BackgroundThread, AThrowingTaskThrowsFromItsFutureAndTheNextOnesRun)
{
  jitter::BackgroundThread background;
  auto failing = background.Start([]() -> int { throw std::runtime_error("task"); });
  auto next = background.Start([] { return 42; });
  EXPECT_THROW(failing.get(), std::runtime_error);
  EXPECT_EQ(next.get(), 42);
}

TEST(BackgroundThread, AForkedChildRunsItsTasksItself)
{
  jitter::BackgroundThread background;
  ASSERT_NE(
    background.Start([] { return std::this_thread::get_id(); }).get(), std::this_thread::get_id());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    // The kept thread is not in the child: the task must not wait for it.
    auto ran = background.Start([] { return std::this_thread::get_id(); });
    const bool here = ran.wait_for(std::chrono::seconds(0)) == std::future_status::ready &&
                      ran.get() == std::this_thread::get_id();
    ::_exit(here ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

} // namespace
