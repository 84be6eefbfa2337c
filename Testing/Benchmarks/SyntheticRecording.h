// SPDX-License-Identifier: BSD-3-Clause
// Recordings of any size for the benchmarks, made on the fly (never committed): joints
// moving smoothly, and for a "dirty" recording an artifact about every 20 poses per joint.
#ifndef SyntheticRecording_h
#define SyntheticRecording_h

#include "JointTable.h"

#include <cstddef>

namespace jitter_benchmarks
{

// `poses` poses at `rate` Hz of `joints` joints, in metres; deterministic.
jitter::JointTable MakeRecording(std::size_t poses, std::size_t joints, double rate, bool dirty);

// The same recording, kept between benchmarks of the same size.
const jitter::JointTable& CachedRecording(
  std::size_t poses, std::size_t joints, double rate, bool dirty);

} // namespace jitter_benchmarks

#endif
