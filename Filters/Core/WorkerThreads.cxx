// SPDX-License-Identifier: BSD-3-Clause
#include "WorkerThreads.h"

#include <algorithm>
#include <system_error>
#include <utility>

namespace jitter
{
namespace
{
// Set on a thread while it runs pieces: a round asked for from there runs on it alone.
thread_local bool InPiece = false;
} // namespace

WorkerThreads& WorkerThreads::Shared()
{
  static WorkerThreads threads;
  return threads;
}

WorkerThreads::~WorkerThreads()
{
  if (this->Owner.IsForkedChild())
  {
    // Nothing to wait for, and a thread object never joined cannot be destroyed.
    new std::vector<std::thread>(std::move(this->Threads));
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(this->Mutex);
    this->Ending = true;
  }
  this->Wake.notify_all();
  for (std::thread& thread : this->Threads)
  {
    thread.join();
  }
}

void WorkerThreads::Run(
  std::size_t pieces, const std::function<void(std::size_t)>& work, int threads)
{
  auto alone = [&]
  {
    for (std::size_t p = 0; p < pieces; ++p)
    {
      work(p);
    }
  };
  if (pieces < 2 || threads < 2 || InPiece)
  {
    alone();
    return;
  }
  if (!this->Owner.Claim())
  {
    alone();
    return;
  }
  std::unique_lock<std::mutex> lock(this->Mutex);
  if (this->Busy || this->Ending)
  {
    lock.unlock();
    alone();
    return;
  }
  const std::size_t wanted = std::min(static_cast<std::size_t>(threads) - 1, pieces - 1);
  while (this->Threads.size() < wanted)
  {
    try
    {
      this->Threads.emplace_back(&WorkerThreads::Work, this);
    }
    catch (const std::system_error&)
    {
      break; // no more threads to be had: the round runs on those there are
    }
  }
  this->Busy = true;
  this->Pieces = &work;
  this->Count = pieces;
  this->Next = 0;
  this->Helpers = static_cast<int>(std::min(wanted, this->Threads.size()));
  this->Joined = 0;
  this->Finished = 0;
  this->Failure = nullptr;
  ++this->Round;
  lock.unlock();
  this->Wake.notify_all();

  this->TakePieces();

  lock.lock();
  // Every piece is taken: a helper not woken yet has nothing to join for.
  this->Helpers = this->Joined;
  this->Done.wait(lock, [this] { return this->Finished == this->Joined; });
  this->Pieces = nullptr;
  this->Busy = false;
  const std::exception_ptr failure = std::exchange(this->Failure, nullptr);
  lock.unlock();
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

std::size_t WorkerThreads::Waiting()
{
  const std::lock_guard<std::mutex> lock(this->Mutex);
  return this->Busy ? 0 : this->Threads.size();
}

void WorkerThreads::Work()
{
  InPiece = true; // for good: a kept thread never starts a round of its own
  std::uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(this->Mutex);
  for (;;)
  {
    this->Wake.wait(
      lock, [&] { return this->Ending || (this->Round != seen && this->Joined < this->Helpers); });
    if (this->Ending)
    {
      return;
    }
    seen = this->Round;
    ++this->Joined;
    lock.unlock();
    this->TakePieces();
    lock.lock();
    ++this->Finished;
    this->Done.notify_one();
  }
}

void WorkerThreads::TakePieces()
{
  const bool wasInPiece = std::exchange(InPiece, true);
  for (;;)
  {
    const std::size_t piece = this->Next.fetch_add(1);
    if (piece >= this->Count)
    {
      break;
    }
    try
    {
      (*this->Pieces)(piece);
    }
    catch (...)
    {
      const std::lock_guard<std::mutex> lock(this->Mutex);
      if (!this->Failure)
      {
        this->Failure = std::current_exception();
      }
      this->Next = this->Count; // the pieces not begun are dropped
    }
  }
  InPiece = wasInPiece;
}

} // namespace jitter
