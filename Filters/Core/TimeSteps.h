// SPDX-License-Identifier: BSD-3-Clause
#ifndef TimeSteps_h
#define TimeSteps_h

#include <algorithm>
#include <cstddef>
#include <vector>

namespace jitter
{

// The time step shown at time t: the last one that started at or before t (the first one
// for a time before the recording). `times` is increasing and not empty.
inline std::size_t StepAtTime(const std::vector<double>& times, double t)
{
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  return after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin()) - 1;
}

} // namespace jitter

#endif
