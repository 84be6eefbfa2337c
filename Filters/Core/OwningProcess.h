// SPDX-License-Identifier: BSD-3-Clause
// The process that an object with threads or a mutex of its own works for. A child of a
// fork has a copy of the object but none of its threads, and perhaps its mutex held by one
// of them, never to be released there: in such a child the object must neither wait for
// its threads nor take its mutex. The owner is read without any lock, so that finding out
// is safe whatever the mutex's state.
#ifndef JitterOwningProcess_h
#define JitterOwningProcess_h

#include <atomic>

#include <unistd.h>

namespace jitter
{

class OwningProcess
{
public:
  // Whether this process is a forked child of the one that claimed the object.
  bool IsForkedChild() const
  {
    const long owner = this->Owner.load();
    return owner != 0 && owner != Current();
  }

  // Whether this process may use the object (its threads, its mutex): false in a forked
  // child of the process that claimed it; otherwise the object is this process's from now
  // on. Called before the mutex is taken, so that a fork made while a thread holds it
  // always finds an owner.
  bool Claim()
  {
    if (this->IsForkedChild())
    {
      return false;
    }
    this->Owner.store(Current());
    return true;
  }

private:
  static long Current() { return static_cast<long>(::getpid()); }

  std::atomic<long> Owner{ 0 };
};

} // namespace jitter

#endif
