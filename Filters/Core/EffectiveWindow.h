// SPDX-License-Identifier: BSD-3-Clause
#ifndef EffectiveWindow_h
#define EffectiveWindow_h

#include "JitterTypes.h"

#include <cstddef>
#include <vector>

namespace jitter
{

// The window of each pose, in poses, as Documentation/Algorithm.md ("Window of each pose")
// defines it. For a window in seconds (or milliseconds) the count follows the timestamps,
// so it differs from pose to pose on a variable frame rate. Parameters must be valid.
std::vector<std::size_t> EffectiveWindows(
  const double* times, std::size_t poses, double window, WindowUnit unit);

// The window expressed in seconds, for Seconds and Milliseconds units.
double WindowInSeconds(double window, WindowUnit unit);

} // namespace jitter

#endif
