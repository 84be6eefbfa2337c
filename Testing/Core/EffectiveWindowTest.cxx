// SPDX-License-Identifier: BSD-3-Clause
// The window of each pose, against values worked out by hand from the specification.
#include "EffectiveWindow.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{

using jitter::EffectiveWindows;
using jitter::WindowUnit;

const std::vector<double> Seconds = { 0, 1, 2, 3, 4, 5, 6 };

TEST(EffectiveWindow, PosesIsTheSameForEveryPose)
{
  const auto w = EffectiveWindows(Seconds.data(), Seconds.size(), 4, WindowUnit::Poses);
  EXPECT_EQ(w, std::vector<std::size_t>(7, 4));
}

TEST(EffectiveWindow, SecondsRoundsDownWhenThePreviousStepIsCloser)
{
  // Pose 0, W = 2.4 s: the scan stops at pose 3 (D = 3 >= 2.4), w = 3; the step before
  // had D = 2, and |2.4 - 2| < |2.4 - 3|, so w becomes 2.
  const auto w = EffectiveWindows(Seconds.data(), Seconds.size(), 2.4, WindowUnit::Seconds);
  EXPECT_EQ(w[0], 2u);
  EXPECT_EQ(w[1], 2u);
  EXPECT_EQ(w[2], 2u);
}

TEST(EffectiveWindow, SecondsKeepsTheStopWhenItIsCloserOrTied)
{
  const auto closer = EffectiveWindows(Seconds.data(), Seconds.size(), 2.6, WindowUnit::Seconds);
  EXPECT_EQ(closer[0], 3u); // |2.6 - 2| = 0.6 > |2.6 - 3| = 0.4
  const auto tied = EffectiveWindows(Seconds.data(), Seconds.size(), 2.5, WindowUnit::Seconds);
  EXPECT_EQ(tied[0], 3u); // 0.5 < 0.5 is false: no decrement on a tie
}

TEST(EffectiveWindow, NoDecrementWhenTheStopIsTheLastPose)
{
  // Pose 3, W = 2.4 s: the scan stops at pose 6 = T-1 (D = 3), so w stays 3 although
  // the previous step (D = 2) is closer to W.
  const auto w = EffectiveWindows(Seconds.data(), Seconds.size(), 2.4, WindowUnit::Seconds);
  EXPECT_EQ(w[3], 3u);
}

TEST(EffectiveWindow, RestOfTheRecordingWhenTheWindowRunsPastTheEnd)
{
  // Pose 5, W = 2.4 s: only D = 0 and D = 1 remain, never >= W: w = T-1-p = 1.
  const auto w = EffectiveWindows(Seconds.data(), Seconds.size(), 2.4, WindowUnit::Seconds);
  EXPECT_EQ(w[4], 2u);
  EXPECT_EQ(w[5], 1u);
  EXPECT_EQ(w[6], 0u);
  const auto huge = EffectiveWindows(Seconds.data(), Seconds.size(), 100, WindowUnit::Seconds);
  for (std::size_t p = 0; p < Seconds.size(); ++p)
  {
    EXPECT_EQ(huge[p], Seconds.size() - 1 - p);
  }
}

TEST(EffectiveWindow, ExactHitNeedsNoRounding)
{
  // D = 2 >= 2 stops at pose 2 with w = 2; the step before (D = 1) is farther.
  const auto w = EffectiveWindows(Seconds.data(), Seconds.size(), 2, WindowUnit::Seconds);
  EXPECT_EQ(w[0], 2u);
}

TEST(EffectiveWindow, ZeroSecondsIsAnEmptyWindow)
{
  const auto w = EffectiveWindows(Seconds.data(), Seconds.size(), 0, WindowUnit::Seconds);
  EXPECT_EQ(w, std::vector<std::size_t>(7, 0));
}

TEST(EffectiveWindow, MillisecondsAreThousandthsOfSeconds)
{
  EXPECT_EQ(EffectiveWindows(Seconds.data(), Seconds.size(), 2400, WindowUnit::Milliseconds),
    EffectiveWindows(Seconds.data(), Seconds.size(), 2.4, WindowUnit::Seconds));
  EXPECT_DOUBLE_EQ(jitter::WindowInSeconds(200, WindowUnit::Milliseconds), 0.2);
  EXPECT_EQ(jitter::WindowInSeconds(200, WindowUnit::Milliseconds), 0.2); // bit for bit
}

TEST(EffectiveWindow, VariableFrameRateFollowsTheTimestamps)
{
  // Steps of 0.1, 0.1, 0.5, 0.1, 0.1 s; W = 0.25 s.
  const std::vector<double> t = { 0.0, 0.1, 0.2, 0.7, 0.8, 0.9 };
  const auto w = EffectiveWindows(t.data(), t.size(), 0.25, WindowUnit::Seconds);
  // p=0: stop at 3 (0.7), previous D = 0.2: |0.05| < |0.45| -> 2.
  EXPECT_EQ(w[0], 2u);
  // p=1: stop at 3 (D = 0.6), previous D = 0.1: |0.15| < |0.35| -> 1.
  EXPECT_EQ(w[1], 1u);
  // p=2: stop at 3 (D = 0.5), previous D = 0 (the stop's own pose p): |0.25| < |0.25| is
  // false -> 1.
  EXPECT_EQ(w[2], 1u);
  // p=3: never reaches 0.25 before the end -> T-1-p = 2.
  EXPECT_EQ(w[3], 2u);
}

} // namespace
