// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing recordings: MB/s and samples/s on one hour at 120 Hz of 64 joints
// (432,000 poses, 27.6 million samples), made by the benchmark: as a table, as a C3D, as the
// toolbox's JSON, XLSX and MAT; and a minute of it as a folder of JSON frames.
#include "AtomicFile.h"
#include "Blocks.h"
#include "FormatRegistry.h"
#include "SmpThreads.h"
#include "SyntheticRecording.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>
#include <simdjson.h>

#include "vtkSMPTools.h"

#include <cstdio>
#include <map>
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

// The text table's blocks of lines on `threads` threads as the reader and the writer run
// them (vtkSMPTools' STDThread backend), or one after the other on one; the backend and
// the runner before are back at the end.
class TextThreads
{
public:
  explicit TextThreads(int threads)
    : Backend(vtkSMPTools::GetBackend())
  {
    if (threads < 2)
    {
      return;
    }
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(threads);
    jitter::SetBlockRunner(&jitter::RunOnSmpThreads);
  }
  ~TextThreads()
  {
    jitter::SetBlockRunner(nullptr);
    vtkSMPTools::SetBackend(this->Backend.c_str());
  }
  TextThreads(const TextThreads&) = delete;
  TextThreads& operator=(const TextThreads&) = delete;

private:
  std::string Backend;
};

// The text benchmarks timed on one thread and on two (their `threads` argument).
void OnOneThreadAndTwo(benchmark::internal::Benchmark* benchmark)
{
  benchmark->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
}

void ParseHour(benchmark::State& state)
{
  const std::string& text = HourText();
  const TextThreads threads(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ParseJointTable(text, "hour.tsv");
    benchmark::DoNotOptimize(table.Positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(ParseHour)->Apply(OnOneThreadAndTwo);

void ReadHourFile(benchmark::State& state)
{
  const std::string path = "/tmp/jitter-benchmark-hour.tsv";
  jitter::WriteFileAtomically(path, HourText());
  const TextThreads threads(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ReadJointTableFile(path);
    benchmark::DoNotOptimize(table.Positions.data());
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * HourText().size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(ReadHourFile)->Apply(OnOneThreadAndTwo);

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
  // On the disk, or in memory's own file system (as the end-to-end figures are measured).
  struct stat info;
  const bool inMemory = state.range(1) != 0 && ::stat("/dev/shm", &info) == 0;
  const std::string path =
    std::string(inMemory ? "/dev/shm" : "/tmp") + "/jitter-benchmark-written.tsv";
  const TextThreads threads(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    jitter::WriteJointTableFile(path, table);
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * HourText().size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(WriteHourFile)
  ->ArgNames({ "threads", "tmpfs" })
  ->Args({ 1, 0 })
  ->Args({ 2, 1 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(3);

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

namespace
{

std::size_t FileBytes(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 ? static_cast<std::size_t>(info.st_size) : 0;
}

// The hour in another format, written once by the project's writer; its path and size.
const std::string& HourAs(const std::string& extension, std::size_t& bytes)
{
  static std::map<std::string, std::pair<std::string, std::size_t>> made;
  auto& entry = made[extension];
  if (entry.first.empty())
  {
    entry.first = "/tmp/jitter-benchmark-hour." + extension;
    jitter::WriteJointTableFile(
      entry.first, jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true));
    entry.second = FileBytes(entry.first);
  }
  bytes = entry.second;
  return entry.first;
}

void ReadHourAs(benchmark::State& state, const std::string& extension)
{
  std::size_t bytes = 0;
  const std::string& path = HourAs(extension, bytes);
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ReadJointTableFile(path);
    benchmark::DoNotOptimize(table.Positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

void WriteHourAs(benchmark::State& state, const std::string& extension)
{
  std::size_t bytes = 0;
  HourAs(extension, bytes);
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(HourPoses, Joints, 120.0, true);
  const std::string path = "/tmp/jitter-benchmark-written." + extension;
  for (auto _ : state)
  {
    jitter::WriteJointTableFile(path, table);
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}

void ReadHourJson(benchmark::State& state)
{
  ReadHourAs(state, "json");
}
BENCHMARK(ReadHourJson)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

void WriteHourJson(benchmark::State& state)
{
  WriteHourAs(state, "json");
}
BENCHMARK(WriteHourJson)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

void ReadHourXlsx(benchmark::State& state)
{
  ReadHourAs(state, "xlsx");
}
BENCHMARK(ReadHourXlsx)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void WriteHourXlsx(benchmark::State& state)
{
  WriteHourAs(state, "xlsx");
}
BENCHMARK(WriteHourXlsx)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void ReadHourMat(benchmark::State& state)
{
  ReadHourAs(state, "mat");
}
BENCHMARK(ReadHourMat)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void WriteHourMat(benchmark::State& state)
{
  WriteHourAs(state, "mat");
}
BENCHMARK(WriteHourMat)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// A folder of JSON frames, one file per pose: one minute of 64 joints (7,200 files), as a
// frame folder of an hour would be 432,000 files.
constexpr std::size_t MinutePoses = 7200;

void ReadMinuteFrames(benchmark::State& state)
{
  const std::string folder = "/tmp/jitter-benchmark-frames/";
  ::mkdir(folder.c_str(), 0777);
  jitter::WriteJointTableFile(
    folder, jitter_benchmarks::CachedRecording(MinutePoses, Joints, 120.0, true));
  std::size_t bytes = 0;
  for (std::size_t i = 0; i < MinutePoses; ++i)
  {
    bytes += FileBytes(folder + "pose_" + std::to_string(i) + ".json");
  }
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ReadJointTableFile(folder);
    benchmark::DoNotOptimize(table.Positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * MinutePoses * Joints));
}
BENCHMARK(ReadMinuteFrames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void WriteMinuteFrames(benchmark::State& state)
{
  const std::string folder = "/tmp/jitter-benchmark-frames-written/";
  const jitter::JointTable& table =
    jitter_benchmarks::CachedRecording(MinutePoses, Joints, 120.0, true);
  std::size_t bytes = 0;
  for (auto _ : state)
  {
    jitter::WriteJointTableFile(folder, table);
  }
  for (std::size_t i = 0; i < MinutePoses; ++i)
  {
    const std::string file = folder + "pose_" + std::to_string(i) + ".json";
    bytes += FileBytes(file);
    std::remove(file.c_str());
  }
  ::rmdir(folder.c_str());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * MinutePoses * Joints));
}
BENCHMARK(WriteMinuteFrames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The JSON library, chosen by measure: the hour's JSON text parsed by simdjson On-Demand
// into the recording (the project's reader, in memory) against nlohmann::json's SAX
// parser doing no more than counting its numbers, the least any reader on it would do.
const std::string& HourJsonText()
{
  static std::string text;
  if (text.empty())
  {
    std::size_t bytes = 0;
    const std::string& path = HourAs("json", bytes);
    std::FILE* file = std::fopen(path.c_str(), "rb");
    text.resize(bytes);
    if (file)
    {
      text.resize(std::fread(text.data(), 1, bytes, file));
      std::fclose(file);
    }
  }
  return text;
}

void ParseHourJsonSimdjson(benchmark::State& state)
{
  const std::string& text = HourJsonText();
  for (auto _ : state)
  {
    const jitter::JointTable table = jitter::ParseJointTable(text, "hour.json");
    benchmark::DoNotOptimize(table.Positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(ParseHourJsonSimdjson)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// simdjson doing the same as nlohmann's SAX below: walking the document, counting numbers.
std::size_t CountJsonNumbers(simdjson::ondemand::value value)
{
  std::size_t numbers = 0;
  switch (value.type().value())
  {
    case simdjson::ondemand::json_type::array:
      for (auto item : value.get_array())
      {
        numbers += CountJsonNumbers(item.value());
      }
      break;
    case simdjson::ondemand::json_type::object:
      for (auto field : value.get_object())
      {
        numbers += CountJsonNumbers(field.value());
      }
      break;
    case simdjson::ondemand::json_type::number:
      benchmark::DoNotOptimize(value.get_double().value());
      numbers = 1;
      break;
    default:
      break;
  }
  return numbers;
}

void ParseHourJsonSimdjsonCount(benchmark::State& state)
{
  const simdjson::padded_string text(HourJsonText());
  simdjson::ondemand::parser parser;
  for (auto _ : state)
  {
    simdjson::ondemand::document document = parser.iterate(text);
    simdjson::ondemand::value root = document.get_value();
    benchmark::DoNotOptimize(CountJsonNumbers(root));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(ParseHourJsonSimdjsonCount)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

struct CountNumbers : nlohmann::json_sax<nlohmann::json>
{
  std::size_t Numbers = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return ++this->Numbers, true; }
  bool number_unsigned(number_unsigned_t) override { return ++this->Numbers, true; }
  bool number_float(number_float_t, const string_t&) override { return ++this->Numbers, true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override
  {
    return false;
  }
};

void ParseHourJsonNlohmannSax(benchmark::State& state)
{
  const std::string& text = HourJsonText();
  for (auto _ : state)
  {
    CountNumbers counter;
    nlohmann::json::sax_parse(text, &counter);
    benchmark::DoNotOptimize(counter.Numbers);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * HourPoses * Joints));
}
BENCHMARK(ParseHourJsonNlohmannSax)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

} // namespace
