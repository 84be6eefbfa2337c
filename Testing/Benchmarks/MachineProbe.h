// SPDX-License-Identifier: BSD-3-Clause
// What the machine gives at the moment a benchmark runs. On a virtual machine the figures
// of the same build move by a quarter from one hour to the next, for two reasons measured
// here: a core may run slower than the other (its host core is shared), and memory new
// to the guest is backed by the host only when first touched (a guest that reports its
// free pages gives them back within seconds). The figures on 2 threads, and those of a
// program that allocates hundreds of MB, are to be read beside these.
#ifndef MachineProbe_h
#define MachineProbe_h

#include <benchmark/benchmark.h>

#include <vector>

namespace jitter_benchmarks
{

// Counters: each core's speed at a loop of integer work relative to the fastest
// (core0_speed, ...), what two such loops at once do against one alone (two_at_once, 2
// for two full cores), and how fast 768 MB of memory new to the process is made present
// in huge pages, fresh and just given back by the process (fresh_memory_GBps,
// reused_memory_GBps). Registered with an argument that only tells the rounds apart.
void MachineState(benchmark::State& state);

// The processors this process may run on, and the fastest of them at integer work just
// now (-1 when none can be told).
std::vector<int> AllowedCpus();
int FastestCpu();

// Keeps the calling thread on `cpu` (or, for -1, lets it run on any allowed one again)
// while it lives: a figure on 1 thread taken on the faster core.
class KeptOnCpu
{
public:
  explicit KeptOnCpu(int cpu);
  ~KeptOnCpu();
  KeptOnCpu(const KeptOnCpu&) = delete;
  KeptOnCpu& operator=(const KeptOnCpu&) = delete;

private:
  bool Kept = false;
};

} // namespace jitter_benchmarks

#endif
