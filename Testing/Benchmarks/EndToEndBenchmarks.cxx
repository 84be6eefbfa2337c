// SPDX-License-Identifier: BSD-3-Clause
// The job users run, file to file, as they run it: the jitter-correct program itself
// (start-up included) on generated recordings of 1 minute and 10 minutes at 120 Hz, of 20
// and 64 joints, and on the hour of 64 joints; the output on /dev/shm when there is one, so
// that no disk is in the figures. The fastest of three runs, as the machine allows.
#include "FormatRegistry.h"
#include "MachineProbe.h"
#include "SyntheticRecording.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <spawn.h>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{

// The recording of `poses` poses of `joints` joints, written once per machine boot.
std::string RecordingFile(std::size_t poses, std::size_t joints)
{
  const std::string path = "/tmp/jitter-benchmark-end-to-end-" + std::to_string(poses) + "x" +
                           std::to_string(joints) + ".tsv";
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    jitter::WriteJointTableFile(path, jitter_benchmarks::MakeRecording(poses, joints, 120.0, true));
  }
  return path;
}

std::string OutputFolder()
{
  struct stat info;
  return ::stat("/dev/shm", &info) == 0 && S_ISDIR(info.st_mode) ? "/dev/shm" : "/tmp";
}

// Runs the tool on `input`; false when it fails. Spawned rather than forked: a fork copies
// the page tables of this process, which holds the benchmarks' recordings, and that copy
// (milliseconds) is no part of the tool's time.
bool RunTool(const std::string& input, const std::string& output)
{
  posix_spawn_file_actions_t actions;
  if (::posix_spawn_file_actions_init(&actions) != 0)
  {
    return false;
  }
  ::posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::string tool = JITTER_CORRECT_TOOL;
  std::string quiet = "--quiet";
  std::string in = input;
  std::string out = output;
  char* const arguments[] = { tool.data(), in.data(), out.data(), quiet.data(), nullptr };
  pid_t child = -1;
  const int spawned =
    ::posix_spawn(&child, JITTER_CORRECT_TOOL, &actions, nullptr, arguments, environ);
  ::posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  return spawned == 0 && ::waitpid(child, &status, 0) == child && WIFEXITED(status) &&
         WEXITSTATUS(status) == 0;
}

void EndToEnd(benchmark::State& state)
{
  const auto poses = static_cast<std::size_t>(state.range(0));
  const auto joints = static_cast<std::size_t>(state.range(1));
  const std::string input = RecordingFile(poses, joints);
  const std::string output = OutputFolder() + "/jitter-benchmark-end-to-end-out.tsv";
  double fastest = 1e30;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    if (!RunTool(input, output))
    {
      state.SkipWithError("jitter-correct failed");
      break;
    }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fastest = std::min(fastest, seconds);
    state.SetIterationTime(seconds);
  }
  struct stat info;
  const double bytes = ::stat(input.c_str(), &info) == 0 ? static_cast<double>(info.st_size) : 0;
  std::remove(output.c_str());
  state.counters["fastest_s"] = fastest;
  state.counters["input_MB"] = bytes / 1e6;
  state.counters["MB_per_s"] = bytes / 1e6 / fastest;
}
BENCHMARK(jitter_benchmarks::MachineState)
  ->ArgName("round")
  ->Arg(1)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(5);
BENCHMARK(EndToEnd)
  ->Args({ 7200, 20 })
  ->Args({ 72000, 20 })
  ->Args({ 72000, 64 })
  ->Args({ 432000, 64 })
  ->ArgNames({ "poses", "joints" })
  ->Unit(benchmark::kSecond)
  ->UseManualTime()
  ->Iterations(3);

} // namespace
