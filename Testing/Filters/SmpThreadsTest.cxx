// SPDX-License-Identifier: BSD-3-Clause
// The threads the module's executions run on (SmpThreads.h): a program's choice of SMP
// backend stands unless it allows the module its own threads (as the ParaView plugin does);
// then a Sequential backend gives way to STDThread on this process's share of the cores,
// only during the execution, and never against VTK_SMP_BACKEND_IN_USE.
#include "SmpThreads.h"
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>
#include <thread>

namespace
{

// Sets (or, with null, removes) an environment variable for the test's lifetime.
class Environment
{
public:
  Environment(const char* name, const char* value)
    : Name(name)
  {
    const char* was = std::getenv(name);
    this->Had = was != nullptr;
    this->Was = was ? was : "";
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~Environment()
  {
    this->Had ? ::setenv(this->Name, this->Was.c_str(), 1) : ::unsetenv(this->Name);
  }
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

private:
  const char* Name;
  bool Had = false;
  std::string Was;
};

// The test's own backend and permission, put back when it ends.
class Backend
{
public:
  Backend(const char* name, bool allowed)
    : Was(vtkSMPTools::GetBackend())
    , Allowed(jitter::SmpThreadsScope::GetThreadsWhenSequential())
  {
    vtkSMPTools::SetBackend(name);
    jitter::SmpThreadsScope::SetThreadsWhenSequential(allowed);
  }
  ~Backend()
  {
    vtkSMPTools::SetBackend(this->Was.c_str());
    jitter::SmpThreadsScope::SetThreadsWhenSequential(this->Allowed);
  }
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

private:
  std::string Was;
  bool Allowed;
};

int Cores()
{
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

TEST(SmpThreads, AProgramsChoiceStandsUnlessItAllowsThreads)
{
  const Environment noChoice("VTK_SMP_BACKEND_IN_USE", nullptr);
  const Environment noLimit("VTK_SMP_MAX_THREADS", nullptr);
  const Backend sequential("Sequential", false);
  {
    const jitter::SmpThreadsScope scope;
    EXPECT_STREQ(vtkSMPTools::GetBackend(), "Sequential");
  }
  jitter::SmpThreadsScope::SetThreadsWhenSequential(true);
  {
    const jitter::SmpThreadsScope scope;
    if (Cores() >= 2)
    {
      EXPECT_STREQ(vtkSMPTools::GetBackend(), "STDThread");
      EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), Cores());
    }
    else
    {
      EXPECT_STREQ(vtkSMPTools::GetBackend(), "Sequential"); // one core: nothing to share
    }
  }
  EXPECT_STREQ(vtkSMPTools::GetBackend(), "Sequential");
}

TEST(SmpThreads, TheUsersBackendStands)
{
  const Environment chosen("VTK_SMP_BACKEND_IN_USE", "Sequential");
  const Backend sequential("Sequential", true);
  const jitter::SmpThreadsScope scope;
  EXPECT_STREQ(vtkSMPTools::GetBackend(), "Sequential");
}

TEST(SmpThreads, ThreadsAreTheCoresSharedAmongTheRanksOfTheMachine)
{
  const Environment noLimit("VTK_SMP_MAX_THREADS", nullptr);
  const Environment noMpich("MPI_LOCALNRANKS", nullptr);
  {
    const Environment alone("OMPI_COMM_WORLD_LOCAL_SIZE", nullptr);
    EXPECT_EQ(jitter::SmpThreadsScope::ThreadsOfThisProcess(), Cores());
  }
  {
    const Environment two("OMPI_COMM_WORLD_LOCAL_SIZE", "2");
    EXPECT_EQ(jitter::SmpThreadsScope::ThreadsOfThisProcess(), std::max(1, Cores() / 2));
  }
  {
    const Environment many("OMPI_COMM_WORLD_LOCAL_SIZE", "1000");
    EXPECT_EQ(jitter::SmpThreadsScope::ThreadsOfThisProcess(), 1);
  }
  {
    const Environment garbage("OMPI_COMM_WORLD_LOCAL_SIZE", "two");
    EXPECT_EQ(jitter::SmpThreadsScope::ThreadsOfThisProcess(), Cores());
  }
  const Environment limit("VTK_SMP_MAX_THREADS", "3");
  EXPECT_EQ(jitter::SmpThreadsScope::ThreadsOfThisProcess(), 3);
}

// What backends the filter's progress reports see: its own, sent on the calling thread
// inside the execution, and the executive's, at its start and end.
class BackendSeen : public vtkCommand
{
public:
  static BackendSeen* New() { return new BackendSeen; }
  void Execute(vtkObject*, unsigned long, void*) override
  {
    this->Names.insert(vtkSMPTools::GetBackend());
  }
  std::set<std::string> Names;
};

TEST(SmpThreads, TheFilterRunsOnThreadsOnlyDuringItsExecution)
{
  const Environment noChoice("VTK_SMP_BACKEND_IN_USE", nullptr);
  const Environment noLimit("VTK_SMP_MAX_THREADS", nullptr);
  const Backend sequential("Sequential", true);
  vtkNew<jitter_testing::CountingJointSource> source;
  source->Joints = 2;
  for (int p = 0; p < 50; ++p)
  {
    source->Times.push_back(0.1 * p);
    source->Positions.insert(
      source->Positions.end(), { 0.0, p == 7 ? 1.0 : 0.0, 0.0, 1.0, 0.0, 0.0 });
  }
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  vtkNew<BackendSeen> seen;
  filter->AddObserver(vtkCommand::ProgressEvent, seen);
  filter->UpdateTimeStep(0.0);
  EXPECT_EQ(seen->Names.count("STDThread"), Cores() >= 2 ? 1u : 0u);
  EXPECT_STREQ(vtkSMPTools::GetBackend(), "Sequential");
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 2);
  EXPECT_EQ(filter->GetOutput()->GetPoint(0)[1], 0.0);
}

} // namespace
