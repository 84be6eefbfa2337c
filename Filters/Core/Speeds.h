// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterSpeeds_h
#define JitterSpeeds_h

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace jitter
{

class PositionLayout;

// Euclidean distance in data units, with the operation order that Documentation/Algorithm.md
// fixes ("Detection and the Default correction"), so that thresholds are met or missed
// exactly as in the reference.
inline double SquaredDistance(const double* a, const double* b)
{
  const double dx = b[0] - a[0];
  const double dy = b[1] - a[1];
  const double dz = b[2] - a[2];
  return dx * dx + dy * dy + dz * dz;
}

inline double Distance(const double* a, const double* b)
{
  return std::sqrt(SquaredDistance(a, b));
}

// The rule of a missing sample, for detection and for the speed summaries alike: a
// coordinate that is not finite, or, when asked, the joint exactly at (0, 0, 0).
inline bool IsMissingSample(const double* xyz, bool zerosAreMissing)
{
  const bool finite = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
  return !finite || (zerosAreMissing && xyz[0] == 0.0 && xyz[1] == 0.0 && xyz[2] == 0.0);
}

// Speeds of every joint at one pose, in m/s, along the corrected trajectory: 0 at the
// first pose and where the previous sample is missing, NaN where the sample is missing.
void ComputeSpeeds(const double* times, std::size_t joints, const double* positions,
  const std::uint8_t* missing, double metresPerUnit, std::size_t pose, double* speeds);
// The same for positions laid out as `layout` says (missing flags pose-major).
void ComputeSpeeds(const double* times, const PositionLayout& layout, const double* positions,
  const std::uint8_t* missing, double metresPerUnit, std::size_t pose, double* speeds);

} // namespace jitter

#endif
