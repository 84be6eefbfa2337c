// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterCorrector_h
#define JitterCorrector_h

#include "JitterTypes.h"

#include <string>

namespace jitter
{

// Empty when the parameters are usable, otherwise the reason, naming the parameter.
std::string ValidateParameters(const Parameters& parameters);

// Empty when the timestamps are finite and strictly increasing, otherwise the reason,
// naming the first offending pose.
std::string ValidateTimes(const double* times, std::size_t poses);

// Runs detection and correction over the whole recording, as the specification defines.
// Throws jitter::Error when the parameters or the timestamps are invalid.
Result Correct(const RecordingView& recording, const Parameters& parameters);

} // namespace jitter

#endif
