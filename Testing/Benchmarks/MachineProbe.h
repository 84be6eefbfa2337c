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

namespace jitter_benchmarks
{

// Counters: each core's speed at a loop of integer work relative to the fastest
// (core0_speed, ...), what two such loops at once do against one alone (two_at_once, 2
// for two full cores), and how fast memory new to the process is made present in huge
// pages, fresh and just given back by the process (fresh_memory_GBps,
// reused_memory_GBps). Registered with an argument that only tells the rounds apart.
void MachineState(benchmark::State& state);

} // namespace jitter_benchmarks

#endif
