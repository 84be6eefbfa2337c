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

// A joint's summary with what it takes to count its steps above a threshold again without
// going through the recording: the speeds above the 90th percentile, in ascending order
// (about one step in ten; a threshold lower than that would flag more than one step in
// ten, far more than artifacts ever are).
struct JointSpeeds
{
  SpeedSummary Summary; // StepsAboveThreshold left at 0: see StepsAbove()
  std::vector<double> Fastest;

  // Whether StepsAbove(threshold) can answer from Fastest: for a threshold at or above
  // the 90th percentile (or a joint without a measured step).
  bool CountsAbove(double threshold) const;
  std::size_t StepsAbove(double threshold) const;
};

// The percentile q (0..100) of `values`, as NumPy's default computes it. Reorders
// `values`; NaN when it is empty.
double Percentile(std::vector<double>& values, double q);

// The speeds of joints [begin, end) between consecutive poses of the recording as it is
// (positions pose-major, 3 per joint, in data units; `metresPerUnit` converts), computed
// as detection computes them, summed up into summaries[0 .. end - begin). A sample is
// missing when a coordinate is not finite, or, with `zerosAreMissing`, when it is
// (0, 0, 0); a step from or to a missing sample is not measured. The recording is read in
// memory order, a few joints at a time.
void SummarizeSpeeds(const double* times, std::size_t poses, std::size_t joints,
  const double* positions, std::size_t begin, std::size_t end, double metresPerUnit,
  bool zerosAreMissing, JointSpeeds* summaries);

// The measured steps of joints [begin, end) faster than thresholds[j - begin], counted
// through the recording in memory order into counts[j - begin]: for thresholds that
// JointSpeeds::CountsAbove() cannot answer. A NaN threshold skips its joint.
void CountStepsAbove(const double* times, std::size_t poses, std::size_t joints,
  const double* positions, std::size_t begin, std::size_t end, double metresPerUnit,
  bool zerosAreMissing, const double* thresholds, std::size_t* counts);

} // namespace jitter

#endif
