// SPDX-License-Identifier: BSD-3-Clause
#include "BackgroundThread.h"

#include <unistd.h>

namespace jitter
{

BackgroundThread& BackgroundThread::Shared()
{
  static BackgroundThread thread;
  return thread;
}

BackgroundThread::~BackgroundThread()
{
  const long owner = this->Owner;
  if (owner != 0 && owner != static_cast<long>(::getpid()))
  {
    // A child of a fork has the object but not the thread, and perhaps the mutex as the
    // thread held it: nothing to wait for, and a thread object never joined cannot be
    // destroyed.
    new std::thread(std::move(this->Thread));
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(this->Mutex);
    this->Ending = true;
  }
  this->Wake.notify_one();
  if (this->Thread.joinable())
  {
    this->Thread.join();
  }
}

void BackgroundThread::Queue(std::function<void()> job)
{
  const long process = static_cast<long>(::getpid());
  const long owner = this->Owner;
  if (owner != 0 && owner != process)
  {
    job(); // a child of a fork
    return;
  }
  std::unique_lock<std::mutex> lock(this->Mutex);
  if (!this->Thread.joinable())
  {
    this->Thread = std::thread(&BackgroundThread::Work, this); // std::system_error if none
    this->Owner = process;
  }
  this->Jobs.push_back(std::move(job));
  lock.unlock();
  this->Wake.notify_one();
}

void BackgroundThread::Work()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  for (;;)
  {
    this->Wake.wait(lock, [this] { return this->Ending || !this->Jobs.empty(); });
    if (this->Jobs.empty())
    {
      return; // ending, and nothing left to do
    }
    std::function<void()> job = std::move(this->Jobs.front());
    this->Jobs.pop_front();
    lock.unlock();
    job(); // a packaged task: what it throws goes to its future
    lock.lock();
  }
}

} // namespace jitter
