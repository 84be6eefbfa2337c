// SPDX-License-Identifier: BSD-3-Clause
// Threads kept waiting for the next pieces of work, the calling thread working beside them.
// Reading a recording runs three rounds of pieces per chunk of text, formatting one per
// batch of rows: hundreds of rounds for an hour of capture. A round on threads started for
// it (what VTK 9.2's STDThread backend does at every vtkSMPTools::For) costs about 100 us
// on this machine, most of it the new threads' stacks faulted in again; on threads that
// wait it costs the few microseconds of waking them.
#ifndef JitterWorkerThreads_h
#define JitterWorkerThreads_h

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "OwningProcess.h"

namespace jitter
{

class WorkerThreads
{
public:
  // The process's own, started as they are first needed, ended when the process ends.
  static WorkerThreads& Shared();

  WorkerThreads() = default;
  ~WorkerThreads();
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  // Runs work(p) for every p in [0, pieces) on `threads` threads at most, the calling one
  // included, each taking the next piece left; returns once all are done. Runs them all on
  // the calling thread when one is asked for, from inside a piece, while another caller's
  // pieces run, or in a child process of a fork. When a piece throws, the pieces not yet
  // begun are dropped and the first exception is thrown here once the others are done.
  void Run(std::size_t pieces, const std::function<void(std::size_t)>& work, int threads);

  // The threads waiting now (for the tests).
  std::size_t Waiting();

private:
  void Work(); // a kept thread's life
  void TakePieces();

  std::mutex Mutex;
  std::condition_variable Wake; // a round to join, or the end
  std::condition_variable Done; // the last helper of a round has finished
  std::vector<std::thread> Threads;
  OwningProcess Owner; // the process that started them (OwningProcess.h)
  bool Busy = false;
  bool Ending = false;
  // The round under way, set under the mutex before the helpers are woken.
  const std::function<void(std::size_t)>* Pieces = nullptr;
  std::size_t Count = 0;
  std::atomic<std::size_t> Next{ 0 };
  std::uint64_t Round = 0;
  int Helpers = 0;  // wanted for this round
  int Joined = 0;   // of them, begun
  int Finished = 0; // of them, done
  std::exception_ptr Failure;
};

} // namespace jitter

#endif
