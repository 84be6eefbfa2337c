// SPDX-License-Identifier: BSD-3-Clause
// The one validation of what a correction is given; every interface reports its words.
#ifndef JitterParameterChecks_h
#define JitterParameterChecks_h

#include "JitterTypes.h"

#include <cstddef>
#include <string>

namespace jitter
{

// Empty when the parameters are usable, otherwise the reason, naming the parameter.
std::string ValidateParameters(const Parameters& parameters);

// Empty when the timestamps are finite and strictly increasing, otherwise the reason,
// naming the first offending pose.
std::string ValidateTimes(const double* times, std::size_t poses);

} // namespace jitter

#endif
