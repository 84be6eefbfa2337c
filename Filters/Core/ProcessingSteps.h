// SPDX-License-Identifier: BSD-3-Clause
// The record of what was done to a recording, as the reference toolbox keeps it: the
// metadata key `processing_steps`, whose value is a Python literal list of dicts, one per
// processing step, that the toolbox reads back with ast.literal_eval. A correction adds
// the entry the toolbox's own correct_jitter() adds, so that the toolbox, loading a
// corrected file, sees it was corrected and how.
#ifndef JitterProcessingSteps_h
#define JitterProcessingSteps_h

#include "JitterTypes.h"

#include <string>

namespace jitter
{

// The metadata key of the list.
inline constexpr const char* ProcessingStepsKey = "processing_steps";

// How Python writes the float `value` (repr): the shortest digits that read back to it,
// `.0` after a whole number, and the exponent form below 1e-4 and from 1e16 (`1e-05`,
// `1e+16`). Finite values only.
std::string PythonFloat(double value);

// The entry of one correction with `parameters`:
// {'processing_type': 'correct_jitter', 'velocity_threshold': 1.0, 'window': 5,
//  'window_unit': 'poses', 'method': 'default', 'correct_twitches': True,
//  'correct_jumps': True}
// A window in seconds or milliseconds is written in seconds with the unit 's', as the
// toolbox converts it; the method is the toolbox's name (Methods.h). The parameters must be
// valid (ValidateParameters).
std::string CorrectionStep(const Parameters& parameters);

// The list `steps` (a processing_steps value; blank for a recording that has none) with
// `entry` appended. Throws jitter::Error when `steps` is not a list literal `[...]`.
std::string AppendProcessingStep(const std::string& steps, const std::string& entry);

} // namespace jitter

#endif
