// SPDX-License-Identifier: BSD-3-Clause
// The threads the module's algorithms (the reader, the filter, the writer) run on. VTK's
// default SMP backend, which Debian's ParaView keeps, is Sequential: one core would parse,
// correct and format a recording of an hour. A program that allows it (the ParaView plugin
// does, when it is loaded) has each execution that finds the Sequential backend run in a
// scope of STDThread on this process's share of the cores, unless the user chose the
// backend (VTK_SMP_BACKEND_IN_USE); the process's own backend is back when it ends.
// Results never depend on the number of threads.
#ifndef JitterSmpThreads_h
#define JitterSmpThreads_h

#include "JitterCorrectionFiltersModule.h"

#include <cstddef>
#include <functional>
#include <string>

namespace jitter
{

class JITTERCORRECTIONFILTERS_EXPORT SmpThreadsScope
{
public:
  SmpThreadsScope();
  ~SmpThreadsScope();
  SmpThreadsScope(const SmpThreadsScope&) = delete;
  SmpThreadsScope& operator=(const SmpThreadsScope&) = delete;

  // Off by default: a program's own choice of backend, Sequential included, stands.
  static void SetThreadsWhenSequential(bool allowed);
  static bool GetThreadsWhenSequential();

  // The threads this process may use: the cores, shared among the MPI ranks on this
  // machine (as mpirun tells them), or VTK_SMP_MAX_THREADS when it is set.
  static int ThreadsOfThisProcess();

private:
  std::string Saved; // the backend to go back to; empty when nothing was changed
};

// Runs work(p) for every piece p in [0, pieces) on the threads of the SMP backend in use, a
// piece at a time: how the module's classes hand their pieces of work (a new buffer's
// pages, a table's blocks of lines) to the threads. With STDThread, on as many threads
// kept between rounds (WorkerThreads.h); with any other backend, through vtkSMPTools::For.
JITTERCORRECTIONFILTERS_EXPORT void RunOnSmpThreads(
  std::size_t pieces, const std::function<void(std::size_t)>& work);

} // namespace jitter

#endif
