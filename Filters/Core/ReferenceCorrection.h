// SPDX-License-Identifier: BSD-3-Clause
// The whole correction into new arrays, for tests, benchmarks and fuzzing: the reference
// that the pipeline's in-place correction (InPlaceCorrection, run by blocks of joints on
// several threads) must equal. Nothing in the VTK layer calls it.
#ifndef JitterReferenceCorrection_h
#define JitterReferenceCorrection_h

#include "JitterTypes.h"

namespace jitter
{

// Runs detection and correction over the whole recording, as Documentation/Algorithm.md
// defines them, into a new Result. Throws jitter::Error when the parameters or the
// timestamps are invalid.
Result Correct(const RecordingView& recording, const Parameters& parameters,
  const std::vector<JointSetting>& settings = {});

} // namespace jitter

#endif
