// SPDX-License-Identifier: BSD-3-Clause
// Reader -> filter through the real VTK pipeline on one hour at 120 Hz of 64 joints: the
// first full update (split between parsing, the upstream passes and the correction), then
// one more time request once the result is kept; what progress reporting costs; and the
// filter correcting again after a property change on 1 and 2 threads.
#include "FormatRegistry.h"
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

// What a property change costs in the filter (the input put back, the correction, the
// figures and the artifact table) on a dirty 100k-pose recording, with the joints spread
// over as many threads as asked (vtkSMPTools' STDThread backend).
void FilterCorrectsAgain(benchmark::State& state)
{
  constexpr std::size_t Poses = 100000;
  const auto method = static_cast<int>(state.range(0));
  const auto threads = static_cast<int>(state.range(1));
  // Every joint given a threshold and window of its own (the filter's own values, so that
  // the work is the same): what per-joint parameters cost.
  const bool perJoint = state.range(2) != 0;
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
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetInterpolationMethod(method);
  filter->UpdateTimeStep(0.0);
  for (int j = 0; perJoint && j < filter->GetNumberOfJoints(); ++j)
  {
    filter->AddJointParameters(filter->GetJointName(j), "1", "5");
  }
  filter->UpdateTimeStep(0.0);
  bool other = false;
  for (auto _ : state)
  {
    // A threshold change too small to change the result, but a new correction.
    other = !other;
    filter->SetVelocityThreshold(other ? 1.0 + 1e-12 : 1.0);
    filter->UpdateTimeStep(0.0);
    benchmark::DoNotOptimize(filter->GetOutput()->GetPoints());
  }
  state.counters["threads"] = threads;
  state.counters["per_joint"] = perJoint ? 1 : 0;
  state.counters["corrections"] = filter->GetNumberOfCorrections();
  state.SetItemsProcessed(
    static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(Poses * Joints));
  vtkSMPTools::SetBackend(backend.c_str());
}
BENCHMARK(FilterCorrectsAgain)
  ->ArgNames({ "method", "threads", "per_joint" })
  ->Args({ vtkJitterCorrectionFilter::DEFAULT, 1, 0 })
  ->Args({ vtkJitterCorrectionFilter::DEFAULT, 2, 0 })
  ->Args({ vtkJitterCorrectionFilter::DEFAULT, 1, 1 })
  ->Args({ vtkJitterCorrectionFilter::DEFAULT, 2, 1 })
  ->Args({ vtkJitterCorrectionFilter::PCHIP, 1, 0 })
  ->Args({ vtkJitterCorrectionFilter::PCHIP, 2, 0 })
  ->Args({ vtkJitterCorrectionFilter::CUBIC, 1, 0 })
  ->Args({ vtkJitterCorrectionFilter::CUBIC, 2, 0 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

} // namespace
