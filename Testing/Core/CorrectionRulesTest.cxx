// SPDX-License-Identifier: BSD-3-Clause
// One focused test per rule of the specification, on recordings small enough that every
// expected value is worked out by hand in the comments.
#include "InPlaceCorrection.h"
#include "JitterError.h"
#include "ReferenceCorrection.h"
#include "UndoLog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{

using jitter::Label;

constexpr std::uint8_t None = 0;
constexpr std::uint8_t Twitch = 1;
constexpr std::uint8_t Jump = 2;
constexpr std::uint8_t Held = 3;
constexpr std::uint8_t Detected = 4;

// A one-joint recording moving along x only, one pose per second unless times are given.
struct Line
{
  std::vector<double> Times;
  std::vector<double> Positions;

  explicit Line(const std::vector<double>& x, std::vector<double> times = {})
    : Times(std::move(times))
  {
    if (Times.empty())
    {
      for (std::size_t p = 0; p < x.size(); ++p)
      {
        Times.push_back(static_cast<double>(p));
      }
    }
    for (const double value : x)
    {
      Positions.insert(Positions.end(), { value, 0.0, 0.0 });
    }
  }

  jitter::Result Correct(const jitter::Parameters& parameters) const
  {
    return jitter::Correct({ Times.data(), Positions.data(), Times.size(), 1 }, parameters);
  }
};

jitter::Parameters WithWindow(double window, double threshold = 1.0)
{
  jitter::Parameters parameters;
  parameters.Window = window;
  parameters.VelocityThreshold = threshold;
  return parameters;
}

std::vector<double> Xs(const jitter::Result& result)
{
  std::vector<double> x;
  for (std::size_t i = 0; i < result.Positions.size(); i += 3)
  {
    x.push_back(result.Positions[i]);
  }
  return x;
}

// Interpolated values are compared to 1e-12: a fraction such as 1/3 is not exact in binary.
void ExpectNear(const std::vector<double>& actual, const std::vector<double>& expected)
{
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
  {
    EXPECT_NEAR(actual[i], expected[i], 1e-12) << "pose " << i;
  }
}

TEST(CorrectionRules, SpeedEqualToTheThresholdIsNotAnArtifact)
{
  // 1 m in 1 s is exactly 1 m/s: "speed > v" is strict.
  const auto result = Line({ 0, 1, 2, 2, 2 }).Correct(WithWindow(5));
  EXPECT_EQ(Xs(result), (std::vector<double>{ 0, 1, 2, 2, 2 }));
  EXPECT_EQ(result.Labels, (std::vector<std::uint8_t>(5, None)));
  EXPECT_EQ(result.Totals.CorrectedPoints, 0u);
}

TEST(CorrectionRules, ThresholdComparesTheEuclideanDistance)
{
  // From (0,0,0) to (3,4,0) in 1 s: exactly 5 m/s.
  const std::vector<double> t = { 0, 1, 2, 3 };
  const std::vector<double> p = { 0, 0, 0, 3, 4, 0, 0, 0, 0, 0, 0, 0 };
  const jitter::RecordingView view{ t.data(), p.data(), 4, 1 };
  EXPECT_EQ(jitter::Correct(view, WithWindow(5, 5.0)).Totals.Twitches, 0u);
  const auto detected = jitter::Correct(view, WithWindow(5, 4.999));
  EXPECT_EQ(detected.Totals.Twitches, 1u);
  EXPECT_EQ(detected.Labels[1], Twitch);
}

TEST(CorrectionRules, OneRoundingStepAboveTheThresholdIsDetected)
{
  // Speeds one unit in the last place around the threshold, in every unit and at frame
  // rates that make dt inexact: detection decides on the speed as computed, to the bit,
  // even where it first compares squared distances.
  for (const double scale : { 1.0, 0.01, 0.001 })
  {
    for (const double rate : { 1.0, 30.0, 120.0, 250.0 })
    {
      const double dt = 1.0 / rate;
      const std::vector<double> t = { 0, dt, 2 * dt, 3 * dt };
      const double step = 0.7; // data units
      std::vector<double> p = { 0, 0, 0, step, 0, 0, 0, 0, 0, 0, 0, 0 };
      const double speed = scale * std::sqrt(step * step) / (t[1] - t[0]);
      jitter::Parameters parameters = WithWindow(5, speed);
      parameters.MetresPerUnit = scale;
      const jitter::RecordingView view{ t.data(), p.data(), 4, 1 };
      EXPECT_EQ(jitter::Correct(view, parameters).Labels[1], None) << scale << " " << rate;
      parameters.VelocityThreshold = std::nextafter(speed, 0.0);
      EXPECT_EQ(jitter::Correct(view, parameters).Labels[1], Twitch) << scale << " " << rate;
    }
  }
}

TEST(CorrectionRules, ReturnExactlyAtTheThresholdIsNotATwitch)
{
  // Pose 1 is 2 m away (2 m/s > 1). Pose 2 is back at distance 1 from pose 0: 1 m/s is
  // not < 1, so the scan goes on and the window (3 poses) ends at pose 3: a jump from
  // pose 0 to pose 3 (x = 3): poses 1 and 2 become 1 and 2.
  const auto result = Line({ 0, 2, 1, 3, 3 }).Correct(WithWindow(3));
  ExpectNear(Xs(result), { 0, 1, 2, 3, 3 });
  EXPECT_EQ(result.Labels, (std::vector<std::uint8_t>{ None, Jump, Jump, None, None }));
  EXPECT_EQ(result.Totals.Jumps, 1u);
  EXPECT_EQ(result.Totals.Twitches, 0u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 2u);
}

TEST(CorrectionRules, ReturnJustInsideTheThresholdIsATwitch)
{
  // Same, with pose 2 at 0.999: a twitch from 0 to 2, pose 1 = 0 - 0.5 * (0 - 0.999).
  const auto result = Line({ 0, 2, 0.999, 0.999, 0.999 }).Correct(WithWindow(3));
  EXPECT_DOUBLE_EQ(Xs(result)[1], 0.4995);
  EXPECT_EQ(Xs(result)[2], 0.999); // the anchor itself is not modified
  EXPECT_EQ(result.Labels[1], Twitch);
  EXPECT_EQ(result.Totals.Twitches, 1u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 1u);
}

TEST(CorrectionRules, TheLastPoseNeverStartsAnArtifact)
{
  const auto result = Line({ 0, 0, 0, 5 }).Correct(WithWindow(5));
  EXPECT_EQ(Xs(result), (std::vector<double>{ 0, 0, 0, 5 }));
  EXPECT_EQ(result.Labels, (std::vector<std::uint8_t>(4, None)));
}

TEST(CorrectionRules, JumpAtTheEndOfTheRecording)
{
  // The window (5) runs past the end: the scan stops at the last pose, T-1 = 3.
  // Jump from pose 0 to pose 3 (x = 6): poses 1, 2 -> 2, 4.
  const auto result = Line({ 0, 5, 5, 6 }).Correct(WithWindow(5));
  ExpectNear(Xs(result), { 0, 2, 4, 6 });
  EXPECT_EQ(result.Totals.Jumps, 1u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 2u);
}

TEST(CorrectionRules, WindowBelowTwoHoldsTheOriginalPreviousPosition)
{
  // Window 1: pose 2 jumps 5 m: held at the ORIGINAL pose 1 (x = 0). Pose 3 is then 5 m
  // from the held pose 2, so it is held too, at the ORIGINAL pose 2 (x = 5), not at the
  // corrected one (0). Pose 4 is the last pose. Holds are not counted.
  for (const double window : { 0.0, 1.0 })
  {
    const auto result = Line({ 0, 0, 5, 5, 5 }).Correct(WithWindow(window));
    EXPECT_EQ(Xs(result), (std::vector<double>{ 0, 0, 0, 5, 5 })) << "window " << window;
    EXPECT_EQ(result.Labels, (std::vector<std::uint8_t>{ None, None, Held, Held, None }));
    EXPECT_EQ(result.Totals.Twitches + result.Totals.Jumps + result.Totals.CorrectedPoints, 0u);
  }
}

TEST(CorrectionRules, HoldAfterALeftEventUsesTheOriginalPrevious)
{
  // A window in seconds longer than the recording is T-1-p poses: 2 at pose 3, 1 at pose
  // 4. Pose 3 twitches (back at pose 4), twitch correction off: left, labelled 4. Pose 4
  // is then 5 m from pose 3 with a 1-pose window: held at the original pose 3 (x = 5).
  auto parameters = WithWindow(100);
  parameters.Unit = jitter::WindowUnit::Seconds;
  parameters.CorrectTwitches = false;
  const auto result = Line({ 0, 0, 0, 5, 0, 0 }).Correct(parameters);
  EXPECT_EQ(Xs(result), (std::vector<double>{ 0, 0, 0, 5, 5, 0 }));
  EXPECT_EQ(result.Labels, (std::vector<std::uint8_t>{ None, None, None, Detected, Held, None }));
}

TEST(CorrectionRules, InPlaceOverJointRangesEqualsOneRunAndUndoRestoresTheInput)
{
  // Four joints with twitches, jumps and holds in a seconds window.
  const std::size_t poses = 30;
  const std::size_t joints = 4;
  std::vector<double> t, p;
  for (std::size_t i = 0; i < poses; ++i)
  {
    t.push_back(0.1 * static_cast<double>(i) + (i % 3 == 0 ? 0.02 : 0.0));
    for (std::size_t j = 0; j < joints; ++j)
    {
      const double kick = ((i + j) % 7 == 3) ? 0.9 : ((i * (j + 1)) % 11 == 5 ? -0.6 : 0.0);
      p.insert(p.end(), { 0.01 * static_cast<double>(i) + kick, static_cast<double>(j), 0.5 });
    }
  }
  for (const auto method : { jitter::Method::Default, jitter::Method::Akima })
  {
    auto parameters = WithWindow(0.35);
    parameters.Unit = jitter::WindowUnit::Seconds;
    parameters.InterpolationMethod = method;
    const auto whole = jitter::Correct({ t.data(), p.data(), poses, joints }, parameters);
    ASSERT_GT(whole.Totals.CorrectedPoints, 0u);

    std::vector<double> positions = p;
    std::vector<std::uint8_t> labels(poses * joints), missing(poses * joints);
    jitter::UndoLog undo;
    const jitter::InPlaceCorrection correction(t.data(), poses, joints, parameters);
    jitter::Counts sum;
    for (const auto& [begin, end] :
      { std::pair<std::size_t, std::size_t>{ 0, 1 }, { 1, 3 }, { 3, 4 } })
    {
      const auto counts =
        correction.Run(positions.data(), labels.data(), missing.data(), begin, end, &undo);
      sum.Twitches += counts.Twitches;
      sum.Jumps += counts.Jumps;
      sum.CorrectedPoints += counts.CorrectedPoints;
    }
    EXPECT_EQ(positions, whole.Positions);
    EXPECT_EQ(labels, whole.Labels);
    EXPECT_EQ(sum.Twitches, whole.Totals.Twitches);
    EXPECT_EQ(sum.Jumps, whole.Totals.Jumps);
    EXPECT_EQ(sum.CorrectedPoints, whole.Totals.CorrectedPoints);
    EXPECT_GT(undo.Size(), 0u);
    undo.Restore(positions.data());
    EXPECT_EQ(undo.Size(), 0u);
    EXPECT_EQ(positions, p);
  }
}

TEST(UndoLog, ARecordingCorrectedAgainHoldsOnlyItsLastOriginals)
{
  // As a filter does on every property change: the input put back, then the logs filled
  // by the threads taken in. A log holding on to the blocks of every correction before
  // would grow with each change.
  std::vector<double> positions(3 * 400000, 1.5);
  const double changed[3] = { 2.5, 3.5, 4.5 };
  jitter::UndoLog kept;
  std::size_t roomOfOne = 0;
  for (int change = 0; change < 6; ++change)
  {
    kept.Restore(positions.data());
    jitter::UndoLog threads[2];
    for (std::size_t sample = 0; sample < 400000; ++sample)
    {
      threads[sample % 2].Add(sample, positions.data() + 3 * sample);
      std::copy_n(changed, 3, positions.data() + 3 * sample);
    }
    if (change == 0)
    {
      roomOfOne = threads[0].Room() + threads[1].Room();
      ASSERT_GT(roomOfOne, 0u);
    }
    kept.Take(threads[0]);
    kept.Take(threads[1]);
    EXPECT_EQ(threads[0].Room(), 0u);
    EXPECT_EQ(kept.Size(), 400000u);
    EXPECT_EQ(kept.Room(), roomOfOne) << "after change " << change;
  }
  kept.Restore(positions.data());
  EXPECT_EQ(positions, std::vector<double>(3 * 400000, 1.5));
}

std::vector<jitter::Event> EventsOf(const Line& line, const jitter::Parameters& parameters)
{
  std::vector<double> positions = line.Positions;
  const std::size_t poses = line.Times.size();
  std::vector<std::uint8_t> labels(poses), missing(poses);
  std::vector<jitter::Event> events;
  jitter::InPlaceCorrection(line.Times.data(), poses, 1, parameters)
    .Run(positions.data(), labels.data(), missing.data(), 0, 1, nullptr, &events);
  return events;
}

void ExpectEvent(
  const jitter::Event& e, jitter::Label type, std::size_t first, std::size_t last, double peak)
{
  EXPECT_EQ(e.Type, type);
  EXPECT_EQ(e.FirstPose, first);
  EXPECT_EQ(e.LastPose, last);
  EXPECT_DOUBLE_EQ(e.PeakSpeed, peak);
}

TEST(CorrectionRules, EventsListEveryArtifactWithItsPosesAndPeakSpeed)
{
  // Twitch 0 -> 3: poses 1 and 2; the input moves 5 m in 1 s into it and out of it.
  auto events = EventsOf(Line({ 0, 5, 5, 0, 0, 0 }), WithWindow(5));
  ASSERT_EQ(events.size(), 1u);
  ExpectEvent(events[0], jitter::Label::Twitch, 1, 2, 5.0);
  // Two holds (window 1): each at the speed that started it.
  events = EventsOf(Line({ 0, 0, 5, 5, 5 }), WithWindow(1));
  ASSERT_EQ(events.size(), 2u);
  ExpectEvent(events[0], jitter::Label::Held, 2, 2, 5.0);
  ExpectEvent(events[1], jitter::Label::Held, 3, 3, 5.0);
  // A twitch left (correction off), then the jump it leads to: 2..4 at 5 m/s.
  auto noTwitches = WithWindow(5);
  noTwitches.CorrectTwitches = false;
  events = EventsOf(Line({ 0, 5, 0, 0, 0, 0 }), noTwitches);
  ASSERT_EQ(events.size(), 2u);
  ExpectEvent(events[0], jitter::Label::Detected, 1, 1, 5.0);
  ExpectEvent(events[1], jitter::Label::Jump, 2, 4, 5.0);
  // A window cut by a gap: left, covering the poses before the gap.
  events = EventsOf(Line({ 0, 0, 3, 3, std::nan(""), 0, 0 }), WithWindow(5));
  ASSERT_EQ(events.size(), 1u);
  ExpectEvent(events[0], jitter::Label::Detected, 2, 3, 3.0);
  // No artifact, no event.
  EXPECT_TRUE(EventsOf(Line({ 0, 0.5, 1, 1.5 }), WithWindow(5)).empty());
}

TEST(CorrectionRules, CorrectedOnceIsNeverDetectedAgain)
{
  // Twitch from pose 0 to pose 3: poses 1 and 2 become 0. Were pose 2 examined again it
  // would be 5 m from the corrected pose 1 and start a second twitch.
  const auto result = Line({ 0, 5, 5, 0, 0, 0 }).Correct(WithWindow(5));
  EXPECT_EQ(Xs(result), (std::vector<double>(6, 0.0)));
  EXPECT_EQ(result.Labels, (std::vector<std::uint8_t>{ None, Twitch, Twitch, None, None, None }));
  EXPECT_EQ(result.Totals.Twitches, 1u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 2u);
}

TEST(CorrectionRules, TheEndAnchorIsExaminedAndMayStartANewArtifact)
{
  // Twitch 0 -> 2 corrects pose 1; pose 2 (the anchor) is examined normally; pose 3 then
  // starts a second twitch, 2 -> 4.
  const auto result = Line({ 0, 5, 0, 5, 0, 0, 0 }).Correct(WithWindow(5));
  EXPECT_EQ(Xs(result), (std::vector<double>(7, 0.0)));
  EXPECT_EQ(result.Totals.Twitches, 2u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 2u);
}

TEST(CorrectionRules, ReturnSpeedUsesTheSingleStepAndInterpolationTheTimestamps)
{
  // Steps of 1, 4, 1, 1 s. Pose 1 is 3 m away in 1 s. Pose 2 is 3 m from pose 0: divided
  // by the single step (1 s) that is 3 m/s, no twitch (divided by t[2]-t[0] = 5 s it would
  // be one). Pose 3: 2 m/s. Pose 4 is the last pose: a jump from pose 0 to pose 4 (x = 2)
  // over 7 s: x(q) = 2 * t(q) / 7 for t = 1, 5, 6.
  const auto result = Line({ 0, 3, 3, 2, 2 }, { 0, 1, 5, 6, 7 }).Correct(WithWindow(5));
  const auto x = Xs(result);
  EXPECT_NEAR(x[1], 2.0 / 7.0, 1e-15);
  EXPECT_NEAR(x[2], 10.0 / 7.0, 1e-15);
  EXPECT_NEAR(x[3], 12.0 / 7.0, 1e-15);
  EXPECT_EQ(x[4], 2.0);
  EXPECT_EQ(result.Totals.Jumps, 1u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 3u);
}

TEST(CorrectionRules, DisabledTwitchIsLeftAndDetectionResumesAtTheNextPose)
{
  // Pose 1 twitches (back at pose 2), twitch correction off: pose 1 stays, labelled
  // detected. Pose 2 is then 5 m from pose 1: no return within the window, which ends
  // at the last pose 5: a jump from pose 1 (x = 5) to pose 5 (x = 0) over 4 s:
  // poses 2, 3, 4 -> 3.75, 2.5, 1.25.
  auto parameters = WithWindow(5);
  parameters.CorrectTwitches = false;
  const auto result = Line({ 0, 5, 0, 0, 0, 0 }).Correct(parameters);
  EXPECT_EQ(Xs(result), (std::vector<double>{ 0, 5, 3.75, 2.5, 1.25, 0 }));
  EXPECT_EQ(result.Labels, (std::vector<std::uint8_t>{ None, Detected, Jump, Jump, Jump, None }));
  EXPECT_EQ(result.Totals.Twitches, 0u);
  EXPECT_EQ(result.Totals.Jumps, 1u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 3u);
}

TEST(CorrectionRules, BothDisabledLeaveTheInputAndLabelTheEvents)
{
  auto parameters = WithWindow(5);
  parameters.CorrectTwitches = false;
  parameters.CorrectJumps = false;
  const auto result = Line({ 0, 5, 0, 0, 0, 0 }).Correct(parameters);
  EXPECT_EQ(Xs(result), (std::vector<double>{ 0, 5, 0, 0, 0, 0 }));
  EXPECT_EQ(
    result.Labels, (std::vector<std::uint8_t>{ None, Detected, Detected, None, None, None }));
  EXPECT_EQ(result.Totals.Twitches + result.Totals.Jumps + result.Totals.CorrectedPoints, 0u);
}

TEST(CorrectionRules, DisabledJumpIsLeftAndLabelled)
{
  // Window 3: the scan of pose 1 ends at pose 3 without a return.
  auto parameters = WithWindow(3);
  parameters.CorrectJumps = false;
  const auto left = Line({ 0, 5, 5, 5 }).Correct(parameters);
  EXPECT_EQ(Xs(left), (std::vector<double>{ 0, 5, 5, 5 }));
  EXPECT_EQ(left.Labels, (std::vector<std::uint8_t>{ None, Detected, None, None }));
  EXPECT_EQ(left.Totals.Jumps, 0u);
  // With jumps on: a jump from pose 0 to pose 3 (x = 5): 5/3 and 10/3.
  const auto corrected = Line({ 0, 5, 5, 5 }).Correct(WithWindow(3));
  EXPECT_NEAR(Xs(corrected)[1], 5.0 / 3.0, 1e-15);
  EXPECT_NEAR(Xs(corrected)[2], 10.0 / 3.0, 1e-15);
  EXPECT_EQ(corrected.Totals.Jumps, 1u);
}

TEST(CorrectionRules, LengthUnitScalesDistancesToMetres)
{
  // 50 units in 1 s: 0.5 m/s in centimetres (no artifact), 50 m/s in metres (a twitch).
  const Line line({ 0, 50, 0, 0, 0 });
  auto centimetres = WithWindow(5);
  centimetres.MetresPerUnit = 0.01;
  const auto inCm = line.Correct(centimetres);
  EXPECT_EQ(inCm.Totals.Twitches, 0u);
  EXPECT_DOUBLE_EQ(inCm.Speeds[1], 0.5);
  const auto inM = line.Correct(WithWindow(5));
  EXPECT_EQ(inM.Totals.Twitches, 1u);
  // 150 cm in 1 s is 1.5 m/s: a twitch again.
  EXPECT_EQ(Line({ 0, 150, 0, 0, 0 }).Correct(centimetres).Totals.Twitches, 1u);
  auto millimetres = WithWindow(5);
  millimetres.MetresPerUnit = 0.001;
  EXPECT_EQ(Line({ 0, 999, 0, 0, 0 }).Correct(millimetres).Totals.Twitches, 0u);
  EXPECT_EQ(Line({ 0, 1001, 0, 0, 0 }).Correct(millimetres).Totals.Twitches, 1u);
}

TEST(CorrectionRules, SpeedIsAlongTheCorrectedTrajectory)
{
  // No artifact: speeds 0, 1, 2 (m/s). With the twitch of pose 1 corrected: 0, 0, 0.
  const auto clean = Line({ 0, 1, 3 }).Correct(WithWindow(5, 10));
  EXPECT_EQ(clean.Speeds, (std::vector<double>{ 0, 1, 2 }));
  const auto twitch = Line({ 0, 5, 0, 0 }).Correct(WithWindow(5));
  EXPECT_EQ(twitch.Speeds, (std::vector<double>{ 0, 0, 0, 0 }));
}

TEST(CorrectionRules, JointsAreIndependentAndCountedSeparately)
{
  // Joint 0 twitches at pose 1, joint 1 at pose 2; joint 2 is still.
  const std::vector<double> t = { 0, 1, 2, 3, 4 };
  std::vector<double> p(5 * 3 * 3, 0.0);
  p[(1 * 3 + 0) * 3 + 1] = 4.0;  // pose 1, joint 0, y
  p[(2 * 3 + 1) * 3 + 2] = -4.0; // pose 2, joint 1, z
  const auto result = jitter::Correct({ t.data(), p.data(), 5, 3 }, WithWindow(5));
  EXPECT_EQ(result.Totals.Twitches, 2u);
  EXPECT_EQ(result.Totals.CorrectedPoints, 2u);
  EXPECT_EQ(result.Positions, std::vector<double>(p.size(), 0.0));
  EXPECT_EQ(result.Labels[1 * 3 + 0], Twitch);
  EXPECT_EQ(result.Labels[2 * 3 + 1], Twitch);
  EXPECT_EQ(result.Labels[1 * 3 + 1], None);
}

TEST(CorrectionRules, TooShortRecordingsPassThrough)
{
  const auto single = Line({ 7 }).Correct(WithWindow(5));
  EXPECT_EQ(Xs(single), (std::vector<double>{ 7 }));
  EXPECT_EQ(single.Labels, (std::vector<std::uint8_t>{ None }));
  const std::vector<double> t = { 0, 1 };
  const auto empty = jitter::Correct({ t.data(), nullptr, 2, 0 }, WithWindow(5));
  EXPECT_TRUE(empty.Positions.empty());
}

TEST(CorrectionRules, InvalidParametersAreErrorsNamingTheParameter)
{
  const Line line({ 0, 1, 2 });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double threshold : { 0.0, -1.0, nan, inf })
  {
    try
    {
      line.Correct(WithWindow(5, threshold));
      ADD_FAILURE() << "threshold " << threshold << " accepted";
    }
    catch (const jitter::Error& error)
    {
      EXPECT_NE(std::string(error.what()).find("VelocityThreshold"), std::string::npos);
    }
  }
  for (const double window : { -1.0, nan, inf, 2.5 })
  {
    try
    {
      line.Correct(WithWindow(window));
      ADD_FAILURE() << "window " << window << " accepted";
    }
    catch (const jitter::Error& error)
    {
      EXPECT_NE(std::string(error.what()).find("Window"), std::string::npos) << error.what();
    }
  }
  auto seconds = WithWindow(2.5);
  seconds.Unit = jitter::WindowUnit::Seconds;
  EXPECT_NO_THROW(line.Correct(seconds)); // a fraction of a second is fine
}

TEST(CorrectionRules, ARecordingTooLongToComputeWithIsRefused)
{
  // Found by fuzzing: differences of timestamps near the double range overflow.
  EXPECT_THROW(Line({ 0, 1, 2 }, { -1e308, 0, 1e308 }).Correct(WithWindow(5)), jitter::Error);
}

TEST(CorrectionRules, SplineOverflowKeepsTheStraightLine)
{
  // Two knots 1e-300 s apart make the spline's slopes overflow; the corrected pose keeps
  // its straight-line value instead of becoming NaN.
  auto parameters = WithWindow(5, 1e300);
  parameters.InterpolationMethod = jitter::Method::Cubic;
  const std::vector<double> t = { 0, 1e-300, 1, 2, 3, 4 };
  const auto result = Line({ 0, 1, 2e300, 3, 4, 5 }, t).Correct(parameters);
  for (const double x : Xs(result))
  {
    EXPECT_TRUE(std::isfinite(x));
  }
}

TEST(CorrectionRules, TimestampsMustIncreaseStrictly)
{
  const Line repeated({ 0, 1, 2 }, { 0, 1, 1 });
  try
  {
    repeated.Correct(WithWindow(5));
    ADD_FAILURE() << "a repeated timestamp was accepted";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("pose 2"), std::string::npos) << error.what();
  }
  EXPECT_THROW(Line({ 0, 1, 2 }, { 0, 2, 1 }).Correct(WithWindow(5)), jitter::Error);
  EXPECT_THROW(
    Line({ 0, 1 }, { 0, std::numeric_limits<double>::quiet_NaN() }).Correct(WithWindow(5)),
    jitter::Error);
}

} // namespace
