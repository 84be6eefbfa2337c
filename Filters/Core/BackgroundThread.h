// SPDX-License-Identifier: BSD-3-Clause
// A thread kept for the tasks that run beside the caller's work: a file's next chunk read
// while this one is parsed, a batch of rows written while the next is formatted. They came
// to a few hundred for an hour of capture, each on a thread started for it (std::async): on
// this machine a new thread costs tens of microseconds, most of it its stack faulted in.
// Tasks run one after another, in the order given; a task must not wait for a later one.
#ifndef JitterBackgroundThread_h
#define JitterBackgroundThread_h

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "OwningProcess.h"

namespace jitter
{

class BackgroundThread
{
public:
  // The process's own, started when first needed, ended when the process ends.
  static BackgroundThread& Shared();

  BackgroundThread() = default;
  ~BackgroundThread();
  BackgroundThread(const BackgroundThread&) = delete;
  BackgroundThread& operator=(const BackgroundThread&) = delete;

  // Queues `task`; the future gives what it returns, or throws what it throws. Throws
  // std::system_error when the thread cannot be started. In the child of a fork, where the
  // thread is not, the task runs at once on the caller.
  template<typename Task>
  auto Start(Task task) -> std::future<decltype(task())>
  {
    using Result = decltype(task());
    auto packaged = std::make_shared<std::packaged_task<Result()>>(std::move(task));
    std::future<Result> result = packaged->get_future();
    this->Queue([packaged] { (*packaged)(); });
    return result;
  }

private:
  void Queue(std::function<void()> job);
  void Work();

  std::mutex Mutex;
  std::condition_variable Wake;
  std::deque<std::function<void()>> Jobs;
  std::thread Thread;
  OwningProcess Owner; // the process that started it (OwningProcess.h)
  bool Ending = false;
};

} // namespace jitter

#endif
