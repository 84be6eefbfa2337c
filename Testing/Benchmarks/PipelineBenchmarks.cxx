// SPDX-License-Identifier: BSD-3-Clause
// Reader -> filter through the real VTK pipeline on one hour at 120 Hz of 64 joints: the
// first full update (split between parsing, the upstream passes and the correction), then
// one more time request once the result is kept; what progress reporting costs; and the
// filter correcting again after a property change on 1 and 2 threads.
#include "FormatRegistry.h"
#include "MachineProbe.h"
#include "SyntheticRecording.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <sys/resource.h>
#include <vector>

namespace
{

constexpr std::size_t HourPoses = 432000;
constexpr std::size_t Joints = 64;

const std::string& HourFile()
{
  static const std::string path = []
  {
    const std::string file = "/tmp/jitter-benchmark-pipeline-hour.tsv";
    jitter::WriteJointTableFile(
      file, jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true));
    return file;
  }();
  return path;
}

// Counts the executions of an algorithm.
class Counter : public vtkCommand
{
public:
  static Counter* New() { return new Counter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  long Count = 0;
};

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void PipelineFirstUpdate(benchmark::State& state)
{
  const std::string& path = HourFile();
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true);
  double parse = 0, update = 0, correct = 0;
  long passes = 0;
  for (auto _ : state)
  {
    vtkNew<vtkJointSequenceReader> reader;
    reader->SetFileName(path.c_str());
    vtkNew<Counter> executions;
    reader->AddObserver(vtkCommand::StartEvent, executions);
    vtkNew<vtkJitterCorrectionFilter> filter;
    filter->SetInputConnection(reader->GetOutputPort());
    auto start = std::chrono::steady_clock::now();
    reader->UpdateInformation();
    parse = Seconds(start);
    start = std::chrono::steady_clock::now();
    filter->UpdateTimeStep(table.Times[HourPoses / 2]);
    update = Seconds(start);
    passes = executions->Count;
    // The correction alone, to split the update: the same update after a property change
    // too small to change the result, which corrects again and pulls nothing.
    filter->SetVelocityThreshold(1.0 + 1e-12);
    start = std::chrono::steady_clock::now();
    filter->UpdateTimeStep(table.Times[HourPoses / 2]);
    correct = Seconds(start);
    if (executions->Count != passes)
    {
      state.SkipWithError("the property change pulled the input again");
    }
  }
  state.counters["parse_s"] = parse;
  state.counters["update_s"] = update;
  state.counters["correction_s"] = correct;
  state.counters["passes_s"] = update - correct;
  state.counters["first_update_s"] = parse + update;
  state.counters["upstream_passes"] = static_cast<double>(passes);
}
BENCHMARK(PipelineFirstUpdate)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// What an observer of the progress events does in ParaView's progress handler or
// jitter-correct's progress line: reads the stage's text and the value.
class ProgressWatcher : public vtkCommand
{
public:
  static ProgressWatcher* New() { return new ProgressWatcher; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
    this->Length += text ? std::strlen(text) : 0;
    this->Last = *static_cast<double*>(data);
    ++this->Reports;
  }
  long Reports = 0;
  std::size_t Length = 0;
  double Last = 0.0;
};

// The first full update of the hour (reading included) with the reader and the filter
// watched as ParaView or jitter-correct watch them, and without: how much progress costs.
// Alternated, three of each, the fastest of each kept; and the cost of one report, timed
// alone, times the reports of an update, as an upper bound the noise cannot hide.
void PipelineFirstUpdateProgressCost(benchmark::State& state)
{
  const std::string& path = HourFile();
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true);
  double fastest[2] = { 1e30, 1e30 };
  long reports = 0;
  for (auto _ : state)
  {
    for (int run = 0; run < 6; ++run)
    {
      const bool watched = run % 2 == 1;
      vtkNew<vtkJointSequenceReader> reader;
      reader->SetFileName(path.c_str());
      vtkNew<vtkJitterCorrectionFilter> filter;
      filter->SetInputConnection(reader->GetOutputPort());
      vtkNew<ProgressWatcher> watcher;
      if (watched)
      {
        reader->AddObserver(vtkCommand::ProgressEvent, watcher);
        filter->AddObserver(vtkCommand::ProgressEvent, watcher);
      }
      const auto start = std::chrono::steady_clock::now();
      reader->UpdateInformation();
      filter->UpdateTimeStep(table.Times[HourPoses / 2]);
      fastest[watched] = std::min(fastest[watched], Seconds(start));
      if (watched)
      {
        reports = watcher->Reports;
      }
    }
  }
  // One report as the algorithms make it, observer included.
  vtkNew<vtkJitterCorrectionFilter> lone;
  vtkNew<ProgressWatcher> watcher;
  lone->AddObserver(vtkCommand::ProgressEvent, watcher);
  constexpr int calls = 200000;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < calls; ++i)
  {
    lone->SetProgressText("Correcting jitter");
    lone->UpdateProgress(static_cast<double>(i) / calls);
  }
  const double perReport = Seconds(start) / calls;
  state.counters["unwatched_s"] = fastest[0];
  state.counters["watched_s"] = fastest[1];
  state.counters["reports"] = static_cast<double>(reports);
  state.counters["report_us"] = perReport * 1e6;
  state.counters["bound_percent"] = 100.0 * perReport * static_cast<double>(reports) / fastest[0];
  state.counters["measured_percent"] = 100.0 * (fastest[1] - fastest[0]) / fastest[0];
}
BENCHMARK(PipelineFirstUpdateProgressCost)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void PipelineLaterTimeRequest(benchmark::State& state)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(HourFile().c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true);
  filter->UpdateTimeStep(table.Times[0]);
  vtkNew<Counter> executions;
  reader->AddObserver(vtkCommand::StartEvent, executions);
  std::mt19937 random(7);
  std::uniform_int_distribution<std::size_t> pick(0, HourPoses - 1);
  for (auto _ : state)
  {
    filter->UpdateTimeStep(table.Times[pick(random)]);
    benchmark::DoNotOptimize(filter->GetOutput()->GetPoints());
  }
  state.counters["upstream_passes"] = static_cast<double>(executions->Count);
  state.counters["corrections"] = filter->GetNumberOfCorrections();
}
BENCHMARK(PipelineLaterTimeRequest)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The page faults of this process so far: on a virtual machine, the first touch of a page
// costs microseconds.
long MinorFaults()
{
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// The fraction of this process's anonymous memory in huge pages (smaps_rollup), or -1:
// when the machine's free memory is fragmented, new buffers get 4 KB pages instead.
double HugePageFraction()
{
  std::FILE* file = std::fopen("/proc/self/smaps_rollup", "r");
  if (!file)
  {
    return -1.0;
  }
  char line[256];
  double anonymous = 0.0, huge = 0.0;
  while (std::fgets(line, sizeof(line), file))
  {
    double kilobytes = 0.0;
    if (std::sscanf(line, "Anonymous: %lf kB", &kilobytes) == 1)
    {
      anonymous = kilobytes;
    }
    else if (std::sscanf(line, "AnonHugePages: %lf kB", &kilobytes) == 1)
    {
      huge = kilobytes;
    }
  }
  std::fclose(file);
  return anonymous > 0.0 ? huge / anonymous : -1.0;
}

// What a property change costs in the filter (the input put back, the correction, the
// figures and the artifact table) on a dirty 100k-pose recording, with the joints on one
// thread and on two (vtkSMPTools' STDThread backend). The two are timed pair by pair, one
// filter kept on each thread count, so that both see the machine of the same moment: the
// figures are the medians, and the ratio the median of the pairs' ratios.
void FilterCorrectsAgain(benchmark::State& state)
{
  constexpr std::size_t Poses = 100000;
  const auto method = static_cast<int>(state.range(0));
  // Every joint given a threshold and window of its own (the filter's own values, so that
  // the work is the same): what per-joint parameters cost.
  const bool perJoint = state.range(1) != 0;
  static const std::string path = []
  {
    const std::string file = "/tmp/jitter-benchmark-filter-100k.tsv";
    jitter::WriteJointTableFile(
      file, jitter_benchmarks::CachedRecording(Poses, Joints, 120.0, true));
    return file;
  }();
  const std::string backend = vtkSMPTools::GetBackend();
  if (!vtkSMPTools::SetBackend("STDThread"))
  {
    state.SkipWithError("VTK has no STDThread backend");
    return;
  }
  vtkNew<vtkJointSequenceReader> readers[2];
  vtkNew<vtkJitterCorrectionFilter> filters[2];
  for (int t = 0; t < 2; ++t)
  {
    vtkSMPTools::Initialize(t + 1);
    readers[t]->SetFileName(path.c_str());
    vtkJitterCorrectionFilter* filter = filters[t];
    filter->SetInputConnection(readers[t]->GetOutputPort());
    filter->SetInterpolationMethod(method);
    filter->UpdateTimeStep(0.0);
    for (int j = 0; perJoint && j < filter->GetNumberOfJoints(); ++j)
    {
      filter->AddJointParameters(filter->GetJointName(j), "1", "5");
    }
    filter->UpdateTimeStep(0.0);
  }
  // The thread of the 1-thread updates kept on the core that is the faster when they begin:
  // the second core of a virtual machine may run slower than the first for minutes, and
  // the ratio is then what two threads give against the better of one.
  const int fastest = jitter_benchmarks::FastestCpu();
  std::vector<double> seconds[2];
  std::vector<double> faults[2];
  std::vector<double> ratios;
  bool other = false;
  for (auto _ : state)
  {
    // A threshold change too small to change the result, but a new correction.
    other = !other;
    double pair[2] = { 0.0, 0.0 };
    for (int t = 0; t < 2; ++t)
    {
      vtkSMPTools::Initialize(t + 1);
      const jitter_benchmarks::KeptOnCpu kept(t == 0 ? fastest : -1);
      const long faultsBefore = MinorFaults();
      const auto start = std::chrono::steady_clock::now();
      filters[t]->SetVelocityThreshold(other ? 1.0 + 1e-12 : 1.0);
      filters[t]->UpdateTimeStep(0.0);
      benchmark::DoNotOptimize(filters[t]->GetOutput()->GetPoints());
      pair[t] = Seconds(start);
      seconds[t].push_back(pair[t]);
      faults[t].push_back(static_cast<double>(MinorFaults() - faultsBefore));
    }
    ratios.push_back(pair[0] / pair[1]);
    state.SetIterationTime(pair[0] + pair[1]);
  }
  auto median = [](std::vector<double> values)
  {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
  };
  state.counters["one_thread_ms"] = median(seconds[0]) * 1e3;
  state.counters["two_threads_ms"] = median(seconds[1]) * 1e3;
  state.counters["ratio_median"] = median(ratios);
  state.counters["one_thread_faults"] = median(faults[0]);
  state.counters["two_threads_faults"] = median(faults[1]);
  state.counters["per_joint"] = perJoint ? 1 : 0;
  state.counters["one_thread_cpu"] = fastest;
  state.counters["huge_page_fraction"] = HugePageFraction();
  state.counters["corrections"] = filters[1]->GetNumberOfCorrections();
  if (filters[0]->GetNumberOfCorrections() != filters[1]->GetNumberOfCorrections())
  {
    state.SkipWithError("the two filters did not correct as often");
  }
  vtkSMPTools::SetBackend(backend.c_str());
}
BENCHMARK(jitter_benchmarks::MachineState)
  ->ArgName("round")
  ->Arg(2)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(5);
BENCHMARK(FilterCorrectsAgain)
  ->ArgNames({ "method", "per_joint" })
  ->Args({ vtkJitterCorrectionFilter::DEFAULT, 0 })
  ->Args({ vtkJitterCorrectionFilter::DEFAULT, 1 })
  ->Args({ vtkJitterCorrectionFilter::PCHIP, 0 })
  ->Args({ vtkJitterCorrectionFilter::CUBIC, 0 })
  ->Unit(benchmark::kMillisecond)
  ->UseManualTime()
  ->Iterations(15);
BENCHMARK(jitter_benchmarks::MachineState)
  ->ArgName("round")
  ->Arg(3)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(5);

} // namespace
