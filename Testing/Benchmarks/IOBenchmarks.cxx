// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing joint tables: MB/s and samples/s on one hour at 120 Hz of 64 joints
// (432,000 poses, 27.6 million samples), made in memory by the benchmark.
#include "AtomicFile.h"
#include "FormatRegistry.h"
#include "SyntheticRecording.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <unistd.h>

namespace
{

constexpr std::size_t HourPoses = 432000;
constexpr std::size_t Joints = 64;

const std::string& HourText()
{
  static const std::string text = jitter::FormatJointTable(
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true), '\t');
  return text;
}

void ParseHour(benchmark::State& state)
{
  const std::string& text = HourText();
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ParseJointTable(text, "hour.tsv");
    benchmark::DoNotOptimize(table.Positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(ParseHour)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void ReadHourFile(benchmark::State& state)
{
  const std::string path = "/tmp/jitter-benchmark-hour.tsv";
  jitter::WriteFileAtomically(path, HourText());
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ReadJointTableFile(path);
    benchmark::DoNotOptimize(table.Positions.data());
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * HourText().size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(ReadHourFile)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void FormatHour(benchmark::State& state)
{
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true);
  std::size_t bytes = 0;
  for (auto _ : state)
  {
    const std::string text = jitter::FormatJointTable(table, '\t');
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(FormatHour)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void WriteHourFile(benchmark::State& state)
{
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true);
  const std::string path = "/tmp/jitter-benchmark-written.tsv";
  for (auto _ : state)
  {
    jitter::WriteJointTableFile(path, table);
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * HourText().size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(WriteHourFile)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

} // namespace
