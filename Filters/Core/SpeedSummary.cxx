// SPDX-License-Identifier: BSD-3-Clause
#include "SpeedSummary.h"

#include "Speeds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace jitter
{

namespace
{

const double NaN = std::numeric_limits<double>::quiet_NaN();

// NumPy's blend of the values at two neighbouring ranks: `low` exactly when the fraction
// is 0, `high` when it is 1.
double Blend(double low, double high, double fraction)
{
  return fraction >= 0.5 ? high - (high - low) * (1.0 - fraction) : low + (high - low) * fraction;
}

// The rank of percentile q in n values, split into its whole part and its fraction.
void RankOf(double q, std::size_t n, std::size_t& below, double& fraction)
{
  const double rank = q / 100.0 * static_cast<double>(n - 1);
  below = static_cast<std::size_t>(std::floor(rank));
  fraction = rank - static_cast<double>(below);
}

// Percentiles in ascending order of q, each selection in what the previous one left above
// it: the later ranks cost a fraction of the first.
template<std::size_t N>
std::array<double, N> AscendingPercentiles(
  std::vector<double>& values, const std::array<double, N>& qs)
{
  std::array<double, N> result{};
  const std::size_t n = values.size();
  auto first = values.begin();
  for (std::size_t k = 0; k < N; ++k)
  {
    std::size_t below = 0;
    double fraction = 0.0;
    RankOf(qs[k], n, below, fraction);
    const auto at = values.begin() + static_cast<std::ptrdiff_t>(below);
    std::nth_element(first, at, values.end());
    first = at;
    if (below + 1 >= n)
    {
      result[k] = *at;
      continue;
    }
    // The next rank is the smallest value above the selected one.
    const auto next = at + 1;
    std::nth_element(next, next, values.end());
    result[k] = Blend(*at, *next, fraction);
  }
  return result;
}

} // namespace

double Percentile(std::vector<double>& values, double q)
{
  if (values.empty())
  {
    return NaN;
  }
  return AscendingPercentiles<1>(values, { q })[0];
}

bool JointSpeeds::CountsAbove(double threshold) const
{
  return this->Summary.MeasuredSteps == 0 || threshold >= this->Summary.Percentile90;
}

std::size_t JointSpeeds::StepsAbove(double threshold) const
{
  // Every speed above such a threshold is above the 90th percentile: among the fastest.
  return static_cast<std::size_t>(
    this->Fastest.end() - std::upper_bound(this->Fastest.begin(), this->Fastest.end(), threshold));
}

void SummarizeSpeeds(const double* times, std::size_t poses, std::size_t joints,
  const double* positions, std::size_t begin, std::size_t end, double metresPerUnit,
  bool zerosAreMissing, JointSpeeds* summaries)
{
  // A few joints at a time, pose by pose: each pose's samples of those joints are next to
  // each other, so the recording is read once, in memory order, instead of once per joint
  // with a stride of a whole pose.
  constexpr std::size_t Block = 8;
  std::array<std::vector<double>, Block> speeds;
  for (std::size_t first = begin; first < end; first += Block)
  {
    const std::size_t count = std::min(Block, end - first);
    for (std::size_t b = 0; b < count; ++b)
    {
      speeds[b].clear();
      speeds[b].reserve(poses);
    }
    // Each sample's missing flag is found once, and the block's speeds are computed
    // without branches (a missing step gives a value that is not kept), which lets the
    // square roots and divisions of the block overlap.
    std::array<bool, Block> wasMissing{};
    for (std::size_t b = 0; b < count; ++b)
    {
      wasMissing[b] = poses == 0 || IsMissingSample(positions + (first + b) * 3, zerosAreMissing);
    }
    for (std::size_t p = 1; p < poses; ++p)
    {
      const double dt = times[p] - times[p - 1];
      const double* previous = positions + ((p - 1) * joints + first) * 3;
      const double* current = positions + (p * joints + first) * 3;
      std::array<double, Block> speed{};
      for (std::size_t b = 0; b < count; ++b)
      {
        speed[b] = metresPerUnit * Distance(previous + 3 * b, current + 3 * b) / dt;
      }
      for (std::size_t b = 0; b < count; ++b)
      {
        const bool missing = IsMissingSample(current + 3 * b, zerosAreMissing);
        if (!missing && !wasMissing[b])
        {
          speeds[b].push_back(speed[b]);
        }
        wasMissing[b] = missing;
      }
    }
    for (std::size_t b = 0; b < count; ++b)
    {
      std::vector<double>& values = speeds[b];
      JointSpeeds& out = summaries[first - begin + b];
      out = JointSpeeds{};
      SpeedSummary& s = out.Summary;
      s.MeasuredSteps = values.size();
      if (values.empty())
      {
        s.Percentile50 = s.Percentile90 = s.Percentile99 = s.Percentile99_9 = s.Maximum = NaN;
        continue;
      }
      const std::array<double, 5> p =
        AscendingPercentiles<5>(values, { 50.0, 90.0, 99.0, 99.9, 100.0 });
      s.Percentile50 = p[0];
      s.Percentile90 = p[1];
      s.Percentile99 = p[2];
      s.Percentile99_9 = p[3];
      s.Maximum = p[4];
      // What the selections left above the 90th percentile's rank holds every speed above it.
      std::size_t below = 0;
      double fraction = 0.0;
      RankOf(90.0, values.size(), below, fraction);
      std::copy_if(values.begin() + static_cast<std::ptrdiff_t>(below), values.end(),
        std::back_inserter(out.Fastest), [&s](double v) { return v > s.Percentile90; });
      std::sort(out.Fastest.begin(), out.Fastest.end());
    }
  }
}

void CountStepsAbove(const double* times, std::size_t poses, std::size_t joints,
  const double* positions, std::size_t begin, std::size_t end, double metresPerUnit,
  bool zerosAreMissing, const double* thresholds, std::size_t* counts)
{
  std::fill(counts, counts + (end - begin), 0);
  for (std::size_t p = 1; p < poses; ++p)
  {
    const double dt = times[p] - times[p - 1];
    for (std::size_t j = begin; j < end; ++j)
    {
      const double threshold = thresholds[j - begin];
      const double* a = positions + ((p - 1) * joints + j) * 3;
      const double* c = positions + (p * joints + j) * 3;
      if (!std::isnan(threshold) && !IsMissingSample(a, zerosAreMissing) &&
          !IsMissingSample(c, zerosAreMissing))
      {
        counts[j - begin] += metresPerUnit * Distance(a, c) / dt > threshold ? 1 : 0;
      }
    }
  }
}

} // namespace jitter
