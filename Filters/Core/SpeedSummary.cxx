// SPDX-License-Identifier: BSD-3-Clause
#include "SpeedSummary.h"

#include "Speeds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jitter
{

namespace
{

bool IsMissing(const double* xyz, bool zerosAreMissing)
{
  const bool finite = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
  return !finite || (zerosAreMissing && xyz[0] == 0.0 && xyz[1] == 0.0 && xyz[2] == 0.0);
}

} // namespace

double Percentile(std::vector<double>& values, double q)
{
  if (values.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double rank = q / 100.0 * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  // Selection instead of a full sort: a long recording has millions of steps per joint.
  std::nth_element(
    values.begin(), values.begin() + static_cast<std::ptrdiff_t>(below), values.end());
  const double low = values[below];
  if (above == below)
  {
    return low;
  }
  // The next rank is the smallest value above the selected one.
  const double high =
    *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(above), values.end());
  // NumPy's own blend, which returns `low` exactly when the fraction is 0 and `high` when
  // it is 1.
  const double fraction = rank - static_cast<double>(below);
  return fraction >= 0.5 ? high - (high - low) * (1.0 - fraction) : low + (high - low) * fraction;
}

SpeedSummary SummarizeSpeeds(const double* times, std::size_t poses, std::size_t joints,
  const double* positions, std::size_t joint, double metresPerUnit, bool zerosAreMissing,
  double threshold, std::vector<double>& scratch)
{
  SpeedSummary summary;
  scratch.clear();
  const double* previous = nullptr;
  for (std::size_t p = 0; p < poses; ++p)
  {
    const double* current = positions + (p * joints + joint) * 3;
    if (IsMissing(current, zerosAreMissing))
    {
      previous = nullptr;
      continue;
    }
    if (previous)
    {
      const double speed = metresPerUnit * Distance(previous, current) / (times[p] - times[p - 1]);
      scratch.push_back(speed);
      summary.StepsAboveThreshold += speed > threshold ? 1 : 0;
    }
    previous = current;
  }
  summary.MeasuredSteps = scratch.size();
  summary.Maximum = scratch.empty() ? std::numeric_limits<double>::quiet_NaN()
                                    : *std::max_element(scratch.begin(), scratch.end());
  summary.Percentile99_9 = Percentile(scratch, 99.9);
  summary.Percentile99 = Percentile(scratch, 99.0);
  summary.Percentile90 = Percentile(scratch, 90.0);
  summary.Percentile50 = Percentile(scratch, 50.0);
  return summary;
}

} // namespace jitter
