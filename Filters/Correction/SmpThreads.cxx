// SPDX-License-Identifier: BSD-3-Clause
#include "SmpThreads.h"

#include "WorkerThreads.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace jitter
{
namespace
{
// A positive integer from the environment variable `name`, or 0.
int PositiveFromEnvironment(const char* name)
{
  const char* text = std::getenv(name);
  if (!text)
  {
    return 0;
  }
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && value > 0 && value < 1 << 20 ? static_cast<int>(value) : 0;
}

std::atomic<bool> ThreadsWhenSequential{ false };
} // namespace

void SmpThreadsScope::SetThreadsWhenSequential(bool allowed)
{
  ThreadsWhenSequential = allowed;
}

bool SmpThreadsScope::GetThreadsWhenSequential()
{
  return ThreadsWhenSequential;
}

int SmpThreadsScope::ThreadsOfThisProcess()
{
  if (const int chosen = PositiveFromEnvironment("VTK_SMP_MAX_THREADS"))
  {
    return chosen;
  }
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Open MPI's and MPICH's names for the number of ranks started on this machine.
  int ranksHere = PositiveFromEnvironment("OMPI_COMM_WORLD_LOCAL_SIZE");
  if (ranksHere == 0)
  {
    ranksHere = PositiveFromEnvironment("MPI_LOCALNRANKS");
  }
  return std::max(1, cores / std::max(1, ranksHere));
}

SmpThreadsScope::SmpThreadsScope()
{
  if (!ThreadsWhenSequential || std::getenv("VTK_SMP_BACKEND_IN_USE") ||
      std::string(vtkSMPTools::GetBackend()) != "Sequential")
  {
    return; // the user's or the program's choice
  }
  const int threads = ThreadsOfThisProcess();
  if (threads < 2)
  {
    return;
  }
  this->Saved = "Sequential";
  if (vtkSMPTools::SetBackend("STDThread"))
  {
    vtkSMPTools::Initialize(threads);
  }
}

SmpThreadsScope::~SmpThreadsScope()
{
  if (!this->Saved.empty())
  {
    vtkSMPTools::SetBackend(this->Saved.c_str());
  }
}

void RunOnSmpThreads(std::size_t pieces, const std::function<void(std::size_t)>& work)
{
  // VTK 9.2's STDThread starts its threads at every For: the same number of threads, kept
  // waiting between rounds, do the same work (WorkerThreads.h).
  if (std::strcmp(vtkSMPTools::GetBackend(), "STDThread") == 0)
  {
    WorkerThreads::Shared().Run(pieces, work, vtkSMPTools::GetEstimatedNumberOfThreads());
    return;
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(pieces), 1,
    [&work](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType p = first; p < last; ++p)
      {
        work(static_cast<std::size_t>(p));
      }
    });
}

} // namespace jitter
