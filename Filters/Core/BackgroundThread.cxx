// SPDX-License-Identifier: BSD-3-Clause
#include "BackgroundThread.h"

namespace jitter
{

BackgroundThread& BackgroundThread::Shared()
{
  static BackgroundThread thread;
  return thread;
}

BackgroundThread::~BackgroundThread()
{
  if (this->Owner.IsForkedChild())
  {
    // Nothing to wait for, and a thread object never joined cannot be destroyed.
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
  if (!this->Owner.Claim())
  {
    job();
    return;
  }
  std::unique_lock<std::mutex> lock(this->Mutex);
  if (!this->Thread.joinable())
  {
    this->Thread = std::thread(&BackgroundThread::Work, this); // std::system_error if none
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
