// SPDX-License-Identifier: BSD-3-Clause
#include "MachineProbe.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <pthread.h>
#include <sched.h>
#include <string>
#include <sys/mman.h>
#include <thread>
#include <utility>
#include <vector>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23 // Linux 5.14; the headers of older C libraries lack it
#endif

namespace jitter_benchmarks
{
namespace
{

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Work that touches no memory: its time is the core's alone.
std::uint64_t IntegerWork(std::uint64_t seed)
{
  std::uint64_t x = seed | 1;
  for (int i = 0; i < 20000000; ++i)
  {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
  }
  return x;
}

double TimeOfWork(std::uint64_t seed)
{
  const auto start = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(IntegerWork(seed));
  return Seconds(start);
}

// The loop on a thread kept on `cpu`; 0 when the thread cannot be kept there.
double TimeOnCpu(int cpu)
{
  double seconds = 0.0;
  std::thread worker(
    [cpu, &seconds]
    {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(cpu, &set);
      if (::pthread_setaffinity_np(::pthread_self(), sizeof(set), &set) == 0)
      {
        seconds = TimeOfWork(static_cast<std::uint64_t>(cpu) + 11);
      }
    });
  worker.join();
  return seconds;
}

// The rate, in GB/s, at which `bytes` of new memory, asked for in huge pages, are made
// present; the mapping is added to `kept`, for the caller to give back.
double PopulateRate(std::size_t bytes, std::vector<std::pair<void*, std::size_t>>& kept)
{
  constexpr std::size_t Huge = std::size_t(2) << 20;
  const std::size_t mapped = bytes + Huge;
  void* map = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (map == MAP_FAILED)
  {
    return 0.0;
  }
  kept.emplace_back(map, mapped);
  auto* aligned = reinterpret_cast<char*>(
    (reinterpret_cast<std::uintptr_t>(map) + Huge - 1) & ~static_cast<std::uintptr_t>(Huge - 1));
  ::madvise(aligned, bytes, MADV_HUGEPAGE);
  const auto start = std::chrono::steady_clock::now();
  if (::madvise(aligned, bytes, MADV_POPULATE_WRITE) != 0)
  {
    return 0.0;
  }
  return static_cast<double>(bytes) / Seconds(start) / 1e9;
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

} // namespace

std::vector<int> AllowedCpus()
{
  // Read once, before any thread of the benchmarks is kept on a core.
  static const std::vector<int> cpus = []
  {
    std::vector<int> found;
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (::sched_getaffinity(0, sizeof(allowed), &allowed) != 0)
    {
      return found;
    }
    for (int cpu = 0; cpu < CPU_SETSIZE && found.size() < 8; ++cpu)
    {
      if (CPU_ISSET(cpu, &allowed))
      {
        found.push_back(cpu);
      }
    }
    return found;
  }();
  return cpus;
}

int FastestCpu()
{
  int fastest = -1;
  double best = 0.0;
  for (const int cpu : AllowedCpus())
  {
    const double seconds = TimeOnCpu(cpu);
    if (seconds > 0.0 && (fastest < 0 || seconds < best))
    {
      fastest = cpu;
      best = seconds;
    }
  }
  return fastest;
}

KeptOnCpu::KeptOnCpu(int cpu)
{
  if (cpu < 0)
  {
    return;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  this->Kept = ::pthread_setaffinity_np(::pthread_self(), sizeof(set), &set) == 0;
}

KeptOnCpu::~KeptOnCpu()
{
  if (!this->Kept)
  {
    return;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int cpu : AllowedCpus())
  {
    CPU_SET(cpu, &set);
  }
  ::pthread_setaffinity_np(::pthread_self(), sizeof(set), &set);
}

void MachineState(benchmark::State& state)
{
  const std::vector<int> cpus = AllowedCpus();
  std::vector<std::vector<double>> speeds(cpus.size());
  std::vector<double> together, fresh, reused;
  std::vector<std::pair<void*, std::size_t>> held;
  // About what the hour's positions and labels take: the host may have a few hundred MB at
  // hand, which a smaller probe would measure alone.
  constexpr std::size_t Bytes = std::size_t(768) << 20;
  for (auto _ : state)
  {
    std::vector<double> times;
    for (const int cpu : cpus)
    {
      times.push_back(TimeOnCpu(cpu));
    }
    const double fastest = *std::min_element(times.begin(), times.end());
    for (std::size_t c = 0; c < cpus.size(); ++c)
    {
      speeds[c].push_back(times[c] > 0.0 ? fastest / times[c] : 0.0);
    }
    // Two loops at once, each kept on a core of its own: whether both cores give a core
    // when both are busy.
    if (cpus.size() > 1)
    {
      const auto start = std::chrono::steady_clock::now();
      std::thread first([&cpus] { TimeOnCpu(cpus[0]); });
      TimeOnCpu(cpus[1]);
      first.join();
      together.push_back(2.0 * fastest / Seconds(start));
    }

    // Every mapping is held to the end, so that the next fresh one gets pages the process
    // never had; the reused one gets those just given back.
    fresh.push_back(PopulateRate(Bytes, held));
    ::munmap(held.back().first, held.back().second);
    held.pop_back();
    reused.push_back(PopulateRate(Bytes, held));
  }
  for (const auto& [map, bytes] : held)
  {
    ::munmap(map, bytes);
  }
  for (std::size_t c = 0; c < cpus.size(); ++c)
  {
    state.counters["core" + std::to_string(cpus[c]) + "_speed"] = Median(speeds[c]);
  }
  state.counters["two_at_once"] = Median(together);
  state.counters["fresh_memory_GBps"] = Median(fresh);
  state.counters["reused_memory_GBps"] = Median(reused);
}

} // namespace jitter_benchmarks
