// SPDX-License-Identifier: BSD-3-Clause
// The speed summary that helps choosing thresholds: percentiles as NumPy's default gives
// them (checked against hand-computed ranks and an independent sort-and-blend), and the
// speeds of a recording measured as detection measures them.
#include "SpeedSummary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{

const double NaN = std::numeric_limits<double>::quiet_NaN();

// NumPy's "linear" method written the plain way: sort, then blend the two ranks around
// q/100 * (n - 1).
double SortedPercentile(std::vector<double> values, double q)
{
  std::sort(values.begin(), values.end());
  const double rank = q / 100.0 * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(rank);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (values[high] - values[low]) * (rank - static_cast<double>(low));
}

// One joint per entry of `tracks`, each a list of x coordinates (y = z = 0).
std::vector<double> Positions(const std::vector<std::vector<double>>& tracks)
{
  const std::size_t poses = tracks.front().size();
  std::vector<double> positions(poses * tracks.size() * 3, 0.0);
  for (std::size_t p = 0; p < poses; ++p)
  {
    for (std::size_t j = 0; j < tracks.size(); ++j)
    {
      positions[(p * tracks.size() + j) * 3] = tracks[j][p];
    }
  }
  return positions;
}

std::size_t CountedThrough(const std::vector<double>& times, std::size_t joints,
  const std::vector<double>& positions, std::size_t joint, double metresPerUnit,
  bool zerosAreMissing, double threshold)
{
  std::size_t count = 0;
  jitter::CountStepsAbove(times.data(), times.size(), joints, positions.data(), joint, joint + 1,
    metresPerUnit, zerosAreMissing, &threshold, &count);
  return count;
}

// Joint `joint`'s summary, its steps above `threshold` counted as the filter counts them.
jitter::SpeedSummary Summarize(const std::vector<double>& times, std::size_t joints,
  const std::vector<double>& positions, std::size_t joint, double metresPerUnit,
  bool zerosAreMissing, double threshold)
{
  jitter::JointSpeeds speeds;
  jitter::SummarizeSpeeds(times.data(), times.size(), joints, positions.data(), joint, joint + 1,
    metresPerUnit, zerosAreMissing, &speeds);
  jitter::SpeedSummary s = speeds.Summary;
  s.StepsAboveThreshold =
    speeds.CountsAbove(threshold)
      ? speeds.StepsAbove(threshold)
      : CountedThrough(times, joints, positions, joint, metresPerUnit, zerosAreMissing, threshold);
  return s;
}

} // namespace

TEST(Percentile, HandComputedRanks)
{
  std::vector<double> values{ 5, 1, 4, 2, 3 };
  EXPECT_EQ(jitter::Percentile(values, 50), 3.0);        // rank 2
  EXPECT_EQ(jitter::Percentile(values, 25), 2.0);        // rank 1
  EXPECT_EQ(jitter::Percentile(values, 0), 1.0);         // the smallest
  EXPECT_EQ(jitter::Percentile(values, 100), 5.0);       // the largest
  EXPECT_DOUBLE_EQ(jitter::Percentile(values, 90), 4.6); // rank 3.6: 4 + 0.6 * (5 - 4)
  std::vector<double> even{ 10, 40, 20, 30 };
  EXPECT_EQ(jitter::Percentile(even, 50), 25.0);           // rank 1.5, halfway between 20 and 30
  EXPECT_DOUBLE_EQ(jitter::Percentile(even, 99.9), 39.97); // rank 2.997
}

TEST(Percentile, OneValueOrNone)
{
  std::vector<double> one{ 7.5 };
  for (double q : { 0.0, 50.0, 99.9, 100.0 })
  {
    EXPECT_EQ(jitter::Percentile(one, q), 7.5);
  }
  std::vector<double> none;
  EXPECT_TRUE(std::isnan(jitter::Percentile(none, 50)));
}

TEST(Percentile, AgreesWithSortingWhateverTheOrderAndTies)
{
  std::mt19937 random(20261217);
  std::uniform_real_distribution<double> speed(0.0, 3.0);
  for (std::size_t n : { 2u, 3u, 10u, 999u, 1000u, 4097u })
  {
    std::vector<double> values(n);
    for (double& v : values)
    {
      v = speed(random);
    }
    values[n / 2] = values[0]; // a tie
    for (double q : { 50.0, 90.0, 99.0, 99.9 })
    {
      std::vector<double> copy = values;
      const double expected = SortedPercentile(values, q);
      EXPECT_NEAR(jitter::Percentile(copy, q), expected, 1e-15 * std::fabs(expected))
        << "n=" << n << " q=" << q;
    }
  }
}

TEST(SpeedSummary, AShortTwitchSitsAboveTheRealMovement)
{
  // 10 Hz; joint 0 moves 1 cm per pose except a twitch 1 m out at pose 5; joint 1 is still.
  const std::vector<double> times{ 0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9 };
  std::vector<double> moving;
  for (int p = 0; p < 10; ++p)
  {
    moving.push_back(0.01 * p + (p == 5 ? 1.0 : 0.0));
  }
  const std::vector<double> positions = Positions({ moving, std::vector<double>(10, 0.25) });
  std::vector<double> speeds; // the speeds of joint 0, step by step, as detection computes them
  for (int p = 1; p < 10; ++p)
  {
    speeds.push_back(std::fabs(moving[p] - moving[p - 1]) / (times[p] - times[p - 1]));
  }
  const jitter::SpeedSummary s = Summarize(times, 2, positions, 0, 1.0, false, 1.0);
  EXPECT_EQ(s.MeasuredSteps, 9u);
  EXPECT_EQ(s.StepsAboveThreshold, 2u); // out (10.1 m/s) and back (9.9 m/s)
  std::sort(speeds.begin(), speeds.end());
  EXPECT_EQ(s.Maximum, speeds[8]);
  EXPECT_NEAR(s.Maximum, 10.1, 1e-9);
  EXPECT_EQ(s.Percentile50, speeds[4]); // rank 4
  EXPECT_NEAR(s.Percentile50, 0.1, 1e-9);
  // rank 7.2: 20% of the way from the step back (9.9) to the step out (10.1)
  EXPECT_NEAR(s.Percentile90, speeds[7] + 0.2 * (speeds[8] - speeds[7]), 1e-12);
  EXPECT_NEAR(s.Percentile99, speeds[7] + 0.92 * (speeds[8] - speeds[7]), 1e-12);
  EXPECT_NEAR(s.Percentile99_9, speeds[7] + 0.992 * (speeds[8] - speeds[7]), 1e-12);

  const jitter::SpeedSummary still = Summarize(times, 2, positions, 1, 1.0, false, 1.0);
  EXPECT_EQ(still.MeasuredSteps, 9u);
  EXPECT_EQ(still.StepsAboveThreshold, 0u);
  EXPECT_EQ(still.Maximum, 0.0);
  EXPECT_EQ(still.Percentile50, 0.0);
}

TEST(SpeedSummary, StepsFromOrToAMissingSampleAreNotMeasured)
{
  const std::vector<double> times{ 0, 1, 2, 3, 4, 5 };
  // A NaN at pose 2: steps 2 and 3 are not measured; (0, 0, 0) at pose 4 only with zeros
  // missing.
  std::vector<double> positions = Positions({ { 1, 2, 3, 4, 0, 6 } });
  positions[2 * 3 + 1] = NaN;
  const jitter::SpeedSummary kept = Summarize(times, 1, positions, 0, 1.0, false, 1.5);
  EXPECT_EQ(kept.MeasuredSteps, 3u); // 0->1 (1 m/s), 3->4 (4), 4->5 (6)
  EXPECT_EQ(kept.Maximum, 6.0);
  EXPECT_EQ(kept.Percentile50, 4.0);
  EXPECT_EQ(kept.StepsAboveThreshold, 2u);
  const jitter::SpeedSummary zeros = Summarize(times, 1, positions, 0, 1.0, true, 1.5);
  EXPECT_EQ(zeros.MeasuredSteps, 1u); // 0->1 only
  EXPECT_EQ(zeros.Maximum, 1.0);
  EXPECT_EQ(zeros.StepsAboveThreshold, 0u);

  std::vector<double> gone = Positions({ { NaN, 1, NaN } });
  const jitter::SpeedSummary none = Summarize({ 0, 1, 2 }, 1, gone, 0, 1.0, false, 1.0);
  EXPECT_EQ(none.MeasuredSteps, 0u);
  EXPECT_TRUE(std::isnan(none.Percentile50) && std::isnan(none.Maximum));
}

TEST(SpeedSummary, InMetresPerSecondWithAStrictThreshold)
{
  // Millimetres: 1000 mm in 0.5 s is 2 m/s, exactly; a threshold of 2 is not exceeded.
  const std::vector<double> times{ 0, 0.5, 1.0 };
  const std::vector<double> positions = Positions({ { 0, 1000, 2000 } });
  const jitter::SpeedSummary at = Summarize(times, 1, positions, 0, 0.001, false, 2.0);
  EXPECT_EQ(at.Maximum, 2.0);
  EXPECT_EQ(at.StepsAboveThreshold, 0u);
  const jitter::SpeedSummary below = Summarize(times, 1, positions, 0, 0.001, false, 1.999);
  EXPECT_EQ(below.StepsAboveThreshold, 2u);
}

TEST(SpeedSummary, AnyThresholdCountsAsAFullPassDoes)
{
  // 20 joints (more than one block of joints read together), random speeds with a few
  // very fast steps; every threshold from 0 to past the maximum.
  std::mt19937 random(17);
  std::uniform_real_distribution<double> step(-0.01, 0.01);
  const std::size_t poses = 2001;
  const std::size_t joints = 20;
  std::vector<double> times(poses);
  std::vector<double> positions(poses * joints * 3);
  for (std::size_t p = 0; p < poses; ++p)
  {
    times[p] = static_cast<double>(p) / 100.0;
    for (std::size_t i = 0; i < joints * 3; ++i)
    {
      positions[p * joints * 3 + i] = step(random) + (p % 97 == 0 ? 1.0 : 0.0);
    }
  }
  std::vector<jitter::JointSpeeds> all(joints);
  jitter::SummarizeSpeeds(
    times.data(), poses, joints, positions.data(), 0, joints, 1.0, false, all.data());
  for (std::size_t j = 0; j < joints; ++j)
  {
    const jitter::SpeedSummary one = Summarize(times, joints, positions, j, 1.0, false, 1.0);
    EXPECT_EQ(all[j].Summary.Percentile50, one.Percentile50) << j;
    EXPECT_EQ(all[j].Summary.Percentile99_9, one.Percentile99_9) << j;
    EXPECT_EQ(all[j].Summary.Maximum, one.Maximum) << j;
    EXPECT_EQ(all[j].Summary.MeasuredSteps, poses - 1);
    // The fastest ones kept: above the 90th percentile, about one step in ten.
    EXPECT_LE(all[j].Fastest.size(), (poses - 1) / 10 + 1) << j;
    EXPECT_TRUE(std::is_sorted(all[j].Fastest.begin(), all[j].Fastest.end()));
    for (double threshold = 0.0; threshold < all[j].Summary.Maximum * 1.1; threshold += 0.25)
    {
      const std::size_t counted =
        CountedThrough(times, joints, positions, j, 1.0, false, threshold);
      if (all[j].CountsAbove(threshold))
      {
        EXPECT_EQ(all[j].StepsAbove(threshold), counted) << j << " " << threshold;
      }
      else
      {
        EXPECT_LT(threshold, all[j].Summary.Percentile90);
      }
    }
    // At the 90th percentile itself, from the fastest ones.
    const double p90 = all[j].Summary.Percentile90;
    ASSERT_TRUE(all[j].CountsAbove(p90));
    EXPECT_EQ(all[j].StepsAbove(p90), CountedThrough(times, joints, positions, j, 1.0, false, p90));
  }
  // Counted for a whole block of joints at once, as one at a time.
  std::vector<double> thresholds(joints, 0.02);
  thresholds[3] = std::numeric_limits<double>::quiet_NaN(); // skipped
  std::vector<std::size_t> counts(joints, 99);
  jitter::CountStepsAbove(times.data(), poses, joints, positions.data(), 0, joints, 1.0, false,
    thresholds.data(), counts.data());
  for (std::size_t j = 0; j < joints; ++j)
  {
    EXPECT_EQ(
      counts[j], j == 3 ? 0 : CountedThrough(times, joints, positions, j, 1.0, false, 0.02));
  }
}
