// SPDX-License-Identifier: BSD-3-Clause
// How fast each joint moves in a recording, summed up to help choosing its velocity
// threshold: real movement fills the lower percentiles, artifacts the top of the range.
#ifndef JitterSpeedSummary_h
#define JitterSpeedSummary_h

#include <cstddef>
#include <vector>

namespace jitter
{

struct SpeedSummary
{
  // The steps measured: consecutive poses where neither sample is missing.
  std::size_t MeasuredSteps = 0;
  // In m/s; NaN when no step was measured. Percentiles as NumPy's default ("linear"):
  // the value at rank q/100 * (n - 1) of the n sorted speeds, interpolated between the two
  // nearest ranks.
  double Percentile50;
  double Percentile90;
  double Percentile99;
  double Percentile99_9;
  double Maximum;
  // Measured steps faster than the threshold (strictly, as detection compares).
  std::size_t StepsAboveThreshold = 0;
};

// The percentile q (0..100) of `values`, as NumPy's default computes it. Reorders
// `values`; NaN when it is empty.
double Percentile(std::vector<double>& values, double q);

// The speeds of joint `joint` between consecutive poses of the recording as it is
// (positions pose-major, 3 per joint, in data units; `metresPerUnit` converts), computed
// as detection computes them. A sample is missing when a coordinate is not finite, or,
// with `zerosAreMissing`, when it is (0, 0, 0); a step from or to a missing sample is not
// measured. `scratch` is reused between calls to spare allocations.
SpeedSummary SummarizeSpeeds(const double* times, std::size_t poses, std::size_t joints,
  const double* positions, std::size_t joint, double metresPerUnit, bool zerosAreMissing,
  double threshold, std::vector<double>& scratch);

} // namespace jitter

#endif
