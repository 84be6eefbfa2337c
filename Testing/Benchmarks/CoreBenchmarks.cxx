// SPDX-License-Identifier: BSD-3-Clause
// The correction alone, without any pipeline: samples (one joint at one pose) per second
// for 1k, 100k and 1M poses of 64 joints, clean and dirty, for every method.
#include "InPlaceCorrection.h"
#include "ReferenceCorrection.h"
#include "SpeedSummary.h"
#include "SyntheticRecording.h"

#include <benchmark/benchmark.h>

namespace
{

constexpr std::size_t Joints = 64;

void Correct(benchmark::State& state, jitter::Method method)
{
  const auto poses = static_cast<std::size_t>(state.range(0));
  const bool dirty = state.range(1) != 0;
  const jitter::JointTable& table = jitter_benchmarks::CachedRecording(poses, Joints, 120.0, dirty);
  jitter::Parameters parameters;
  parameters.InterpolationMethod = method;
  const jitter::RecordingView view{ table.Times.data(), table.Positions.data(), poses, Joints };
  std::size_t corrected = 0;
  for (auto _ : state)
  {
    const jitter::Result result = jitter::Correct(view, parameters);
    corrected = result.Totals.CorrectedPoints;
    benchmark::DoNotOptimize(result.Positions.data());
  }
  state.SetItemsProcessed(
    static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(poses * Joints));
  state.counters["corrected_fraction"] =
    static_cast<double>(corrected) / static_cast<double>(poses * Joints);
}

// The engine the filter runs, as after a property change: in place on the buffer that
// holds the recording, the previous correction undone first (outside the timing), its
// memory reused.
void CorrectInPlace(benchmark::State& state, jitter::Method method, bool perJoint = false)
{
  const auto poses = static_cast<std::size_t>(state.range(0));
  const bool dirty = state.range(1) != 0;
  const jitter::JointTable& table = jitter_benchmarks::CachedRecording(poses, Joints, 120.0, dirty);
  jitter::Parameters parameters;
  parameters.InterpolationMethod = method;
  // Per joint: every joint with a threshold and window of its own, the recording's values,
  // so that the work is the same and only the per-joint loop differs.
  std::vector<jitter::JointSetting> settings;
  if (perJoint)
  {
    settings.assign(
      Joints, jitter::JointSetting{ true, parameters.VelocityThreshold, parameters.Window });
  }
  std::vector<double> positions(table.Positions);
  std::vector<std::uint8_t> labels(poses * Joints), missing(poses * Joints);
  jitter::UndoLog undo;
  // One untimed run first: the figures are those of a filter correcting again (its undo
  // blocks and scratch memory already there), not of the first touch of fresh pages, which
  // a single timed run of the 1M-pose recording would otherwise mostly measure.
  {
    const jitter::InPlaceCorrection warmUp(table.Times.data(), poses, Joints, parameters, settings);
    warmUp.Run(positions.data(), labels.data(), missing.data(), 0, Joints, &undo);
  }
  for (auto _ : state)
  {
    state.PauseTiming();
    undo.Restore(positions.data());
    state.ResumeTiming();
    const jitter::InPlaceCorrection correction(
      table.Times.data(), poses, Joints, parameters, settings);
    const auto counts =
      correction.Run(positions.data(), labels.data(), missing.data(), 0, Joints, &undo);
    benchmark::DoNotOptimize(counts);
  }
  state.SetItemsProcessed(
    static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(poses * Joints));
}

// The speed percentiles of every joint (the filter's third output), as the filter computes
// them on each correction: every joint's input speeds, then the selections.
void SummarizeSpeeds(benchmark::State& state)
{
  const auto poses = static_cast<std::size_t>(state.range(0));
  const bool dirty = state.range(1) != 0;
  const jitter::JointTable& table = jitter_benchmarks::CachedRecording(poses, Joints, 120.0, dirty);
  std::vector<jitter::JointSpeeds> speeds(Joints);
  for (auto _ : state)
  {
    jitter::SummarizeSpeeds(table.Times.data(), poses, Joints, table.Positions.data(), 0, Joints,
      1.0, false, speeds.data());
    benchmark::DoNotOptimize(speeds.data());
  }
  state.SetItemsProcessed(
    static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(poses * Joints));
}

void Sizes(benchmark::internal::Benchmark* b)
{
  for (const long poses : { 1000L, 100000L, 1000000L })
  {
    for (const long dirty : { 0L, 1L })
    {
      b->Args({ poses, dirty });
    }
  }
  b->ArgNames({ "poses", "dirty" })->Unit(benchmark::kMillisecond)->UseRealTime();
}

// Repeated, both: per-joint parameters are compared with the recording's own by the
// fastest of five runs each, the machine's noise being larger than the difference.
BENCHMARK_CAPTURE(CorrectInPlace, Default, jitter::Method::Default)->Apply(Sizes)->Repetitions(5);
BENCHMARK_CAPTURE(CorrectInPlace, DefaultPerJoint, jitter::Method::Default, true)
  ->Apply(Sizes)
  ->Repetitions(5);
BENCHMARK_CAPTURE(CorrectInPlace, Cubic, jitter::Method::Cubic)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, PCHIP, jitter::Method::Pchip)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, Akima, jitter::Method::Akima)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, Nearest, jitter::Method::Nearest)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, NearestUp, jitter::Method::NearestUp)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, Previous, jitter::Method::Previous)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, Next, jitter::Method::Next)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, Zero, jitter::Method::Zero)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, SLinear, jitter::Method::SLinear)->Apply(Sizes);
BENCHMARK_CAPTURE(CorrectInPlace, Quadratic, jitter::Method::Quadratic)->Apply(Sizes);
BENCHMARK(SummarizeSpeeds)->Apply(Sizes);
BENCHMARK_CAPTURE(Correct, Default, jitter::Method::Default)->Apply(Sizes);
BENCHMARK_CAPTURE(Correct, Cubic, jitter::Method::Cubic)->Apply(Sizes);
BENCHMARK_CAPTURE(Correct, PCHIP, jitter::Method::Pchip)->Apply(Sizes);
BENCHMARK_CAPTURE(Correct, Akima, jitter::Method::Akima)->Apply(Sizes);

} // namespace
