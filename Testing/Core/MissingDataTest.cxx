// SPDX-License-Identifier: BSD-3-Clause
// Missing samples (a NaN coordinate, or (0, 0, 0) when asked): passed through unchanged,
// never a reference, never a knot; no correction across or into a gap.
#include "ReferenceCorrection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{

const double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint8_t None = 0;
constexpr std::uint8_t Twitch = 1;
constexpr std::uint8_t Jump = 2;
constexpr std::uint8_t Detected = 4;

const jitter::Method AllMethods[] = { jitter::Method::Default, jitter::Method::Linear,
  jitter::Method::Cubic, jitter::Method::Pchip, jitter::Method::Akima };

// One joint along x, one pose per second; NaN in x marks a missing sample.
jitter::Result Correct(const std::vector<double>& x,
  jitter::Method method = jitter::Method::Default, bool zerosMissing = false,
  std::vector<double>* positions = nullptr)
{
  static std::vector<double> times;
  static std::vector<double> storage;
  times.clear();
  storage.clear();
  for (std::size_t p = 0; p < x.size(); ++p)
  {
    times.push_back(static_cast<double>(p));
    // y = 1 so that a valid sample is never (0, 0, 0) unless x says so through NaN rules.
    storage.insert(
      storage.end(), { x[p], std::isnan(x[p]) ? NaN : 1.0, std::isnan(x[p]) ? NaN : 0.0 });
  }
  if (positions)
  {
    storage = *positions;
  }
  jitter::Parameters parameters;
  parameters.InterpolationMethod = method;
  parameters.TreatZerosAsMissing = zerosMissing;
  return jitter::Correct({ times.data(), storage.data(), times.size(), 1 }, parameters);
}

std::vector<double> Xs(const jitter::Result& r)
{
  std::vector<double> x;
  for (std::size_t i = 0; i < r.Positions.size(); i += 3)
  {
    x.push_back(r.Positions[i]);
  }
  return x;
}

// Every missing sample is NaN in the output and every valid one is finite.
void ExpectNoLeak(const jitter::Result& r, const std::vector<double>& x)
{
  for (std::size_t p = 0; p < x.size(); ++p)
  {
    const bool missing = std::isnan(x[p]);
    EXPECT_EQ(r.Missing[p], missing ? 1 : 0) << "pose " << p;
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(std::isnan(r.Positions[3 * p + a]), missing) << "pose " << p << " axis " << a;
    }
    EXPECT_EQ(std::isnan(r.Speeds[p]), missing) << "pose " << p;
  }
}

TEST(MissingData, RunsAtTheStartMiddleAndEndPassThrough)
{
  const std::vector<double> x = { NaN, NaN, 0, 0.1, NaN, NaN, NaN, 0.2, 0.3, NaN };
  for (const auto method : AllMethods)
  {
    const auto r = Correct(x, method);
    ExpectNoLeak(r, x);
    EXPECT_EQ(r.Totals.CorrectedPoints, 0u);
    EXPECT_EQ(r.Labels, std::vector<std::uint8_t>(x.size(), None));
    // Speed restarts at 0 after a gap: 0.1 m in 1 s inside a track.
    EXPECT_EQ(r.Speeds[2], 0.0);
    EXPECT_NEAR(r.Speeds[3], 0.1, 1e-15);
    EXPECT_EQ(r.Speeds[7], 0.0);
  }
}

TEST(MissingData, NoDetectionAcrossAGap)
{
  // After the gap the joint is 5 m away from where it was before it: that is not a
  // movement of 5 m in one step, nothing is detected.
  const std::vector<double> x = { 0, 0, NaN, 5, 5, 5, 5 };
  const auto r = Correct(x);
  EXPECT_EQ(r.Labels, std::vector<std::uint8_t>(x.size(), None));
  EXPECT_EQ(Xs(r)[3], 5.0);
  ExpectNoLeak(r, x);
}

TEST(MissingData, TwitchNextToAGapIsCorrectedOnItsSide)
{
  // The twitch at pose 4 comes back at pose 5, right before the gap: corrected from the
  // samples on its side of the gap (poses 3 and 5), whatever the method.
  const std::vector<double> x = { 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, NaN, NaN, 0.0, 0.0, 0.0 };
  for (const auto method : AllMethods)
  {
    const auto r = Correct(x, method);
    EXPECT_EQ(r.Labels[4], Twitch) << static_cast<int>(method);
    EXPECT_EQ(r.Totals.Twitches, 1u);
    EXPECT_NEAR(Xs(r)[4], 0.0, 1e-12);
    ExpectNoLeak(r, x);
  }
}

TEST(MissingData, WindowCutByAGapIsLeftAsDetected)
{
  // The joint goes 3 m away at pose 2 and is lost at pose 4 before it comes back: the
  // artifact cannot be bounded, so it is left and labelled detected; nothing is counted.
  const std::vector<double> x = { 0, 0, 3, 3, NaN, 0, 0, 0, 0 };
  const auto r = Correct(x);
  EXPECT_EQ(r.Labels[2], Detected);
  EXPECT_EQ(Xs(r)[2], 3.0);
  EXPECT_EQ(r.Totals.Twitches + r.Totals.Jumps + r.Totals.CorrectedPoints, 0u);
  ExpectNoLeak(r, x);
}

TEST(MissingData, MissingSamplesAreNeverInterpolationKnots)
{
  // A jump from pose 2 to pose 7 (window 5); a gap at pose 9. A knot taken from the gap
  // would be NaN and poison the whole spline: the corrected samples stay finite and bounded.
  const std::vector<double> x = { 0, 0.01, 0.02, 2, 2.01, 2.02, 2.03, 2.04, 2.05, NaN, 2.06, 2.07 };
  for (const auto method : AllMethods)
  {
    const auto r = Correct(x, method);
    EXPECT_GE(r.Totals.Jumps, 1u) << static_cast<int>(method);
    ExpectNoLeak(r, x);
    for (std::size_t p = 0; p < x.size(); ++p)
    {
      if (r.Labels[p] == Jump)
      {
        EXPECT_GE(Xs(r)[p], -0.5) << "pose " << p;
        EXPECT_LE(Xs(r)[p], 2.5) << "pose " << p;
      }
    }
  }
}

TEST(MissingData, AJointMissingThroughoutStaysMissing)
{
  const std::vector<double> x(8, NaN);
  for (const auto method : AllMethods)
  {
    const auto r = Correct(x, method);
    ExpectNoLeak(r, x);
    EXPECT_EQ(r.Totals.CorrectedPoints, 0u);
  }
}

TEST(MissingData, OtherJointsAreNotAffected)
{
  // Joint 0 is missing at pose 2; joint 1 twitches at pose 2 and is corrected.
  const std::vector<double> t = { 0, 1, 2, 3, 4 };
  std::vector<double> p(5 * 2 * 3, 0.5);
  for (int a = 0; a < 3; ++a)
  {
    p[(2 * 2 + 0) * 3 + a] = NaN;
  }
  p[(2 * 2 + 1) * 3 + 0] = 4.0;
  jitter::Parameters parameters;
  const auto r = jitter::Correct({ t.data(), p.data(), 5, 2 }, parameters);
  EXPECT_EQ(r.Totals.Twitches, 1u);
  EXPECT_EQ(r.Labels[2 * 2 + 1], Twitch);
  EXPECT_DOUBLE_EQ(r.Positions[(2 * 2 + 1) * 3], 0.5);
  EXPECT_TRUE(std::isnan(r.Positions[(2 * 2 + 0) * 3]));
  EXPECT_EQ(r.Missing[2 * 2 + 0], 1);
  EXPECT_EQ(r.Missing[2 * 2 + 1], 0);
}

TEST(MissingData, ZerosAreMissingOnlyWhenAsked)
{
  // An untracked marker written as (0, 0, 0) between two positions 2 m from the origin.
  std::vector<double> positions;
  const std::vector<std::vector<double>> samples = { { 2, 0, 0 }, { 2, 0, 0 }, { 0, 0, 0 },
    { 0, 0, 0 }, { 2, 0, 0 }, { 2, 0, 0 }, { 2, 0, 0 } };
  for (const auto& s : samples)
  {
    positions.insert(positions.end(), s.begin(), s.end());
  }
  const std::vector<double> unused(samples.size(), 0.0);

  const auto asData = Correct(unused, jitter::Method::Default, false, &positions);
  EXPECT_EQ(asData.Totals.Twitches, 1u); // 2 m/s to the origin and back: a twitch
  EXPECT_EQ(asData.Missing, std::vector<std::uint8_t>(samples.size(), 0));

  const auto asMissing = Correct(unused, jitter::Method::Default, true, &positions);
  EXPECT_EQ(asMissing.Totals.Twitches, 0u);
  EXPECT_EQ(asMissing.Missing, (std::vector<std::uint8_t>{ 0, 0, 1, 1, 0, 0, 0 }));
  // The zeros are kept as they were.
  EXPECT_EQ(asMissing.Positions[6], 0.0);
  EXPECT_EQ(asMissing.Positions[9], 0.0);
  EXPECT_TRUE(std::isnan(asMissing.Speeds[2]));
  EXPECT_EQ(asMissing.Speeds[4], 0.0);
}

} // namespace
