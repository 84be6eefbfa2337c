// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing recordings: MB/s and samples/s on one hour at 120 Hz of 64 joints
// (432,000 poses, 27.6 million samples), made by the benchmark: as a table, and as a C3D.
#include "AtomicFile.h"
#include "FormatRegistry.h"
#include "SyntheticRecording.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <sys/stat.h>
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

// The hour as a new C3D (float storage), made once; its path and size.
const std::string& HourC3d(std::size_t& bytes)
{
  static const std::string path = "/tmp/jitter-benchmark-hour.c3d";
  static std::size_t size = 0;
  if (size == 0)
  {
    jitter::WriteJointTableFile(
      path, jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true));
    struct stat info;
    ::stat(path.c_str(), &info);
    size = static_cast<std::size_t>(info.st_size);
  }
  bytes = size;
  return path;
}

void ReadHourC3d(benchmark::State& state)
{
  std::size_t bytes = 0;
  const std::string& path = HourC3d(bytes);
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ReadJointTableFile(path);
    benchmark::DoNotOptimize(table.Positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(ReadHourC3d)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void WriteHourNewC3d(benchmark::State& state)
{
  std::size_t bytes = 0;
  HourC3d(bytes);
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true);
  const std::string path = "/tmp/jitter-benchmark-written.c3d";
  for (auto _ : state)
  {
    jitter::WriteJointTableFile(path, table);
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(WriteHourNewC3d)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// Over its source, as a corrected C3D is written: every sample compared with the file's.
void WriteHourOverSourceC3d(benchmark::State& state)
{
  std::size_t bytes = 0;
  const std::string& source = HourC3d(bytes);
  const jitter::JointTable table = jitter::ReadJointTableFile(source);
  const std::string path = "/tmp/jitter-benchmark-rewritten.c3d";
  for (auto _ : state)
  {
    jitter::WriteJointTableFile(path, table);
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(WriteHourOverSourceC3d)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

} // namespace
