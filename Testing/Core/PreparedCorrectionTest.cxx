// SPDX-License-Identifier: BSD-3-Clause
// Prepare, then Run over its candidates only, must give what Run gives on its own and what
// the reference correction gives: the same positions, labels, missing flags, counts, events
// and originals, to the bit, however the poses are split between Prepare's calls.
#include "InPlaceCorrection.h"
#include "JitterError.h"
#include "Labels.h"
#include "PositionLayout.h"
#include "Progress.h"
#include "ReferenceCorrection.h"
#include "UndoLog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{

// A recording with every kind of sample the correction meets: smooth motion, twitches
// that return, jumps that stay, missing samples (NaN, and exact zeros), and poses whose
// times are unevenly spaced, so that a window in seconds covers fewer than two poses at
// places (a hold).
struct Dirty
{
  std::size_t Poses;
  std::size_t Joints;
  std::vector<double> Times;
  std::vector<double> Positions;

  Dirty(std::size_t poses, std::size_t joints, unsigned seed)
    : Poses(poses)
    , Joints(joints)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double t = 0.0;
    for (std::size_t p = 0; p < poses; ++p)
    {
      Times.push_back(t);
      t += unit(random) < 0.05 ? 0.2 : 1.0 / 120.0;
    }
    for (std::size_t j = 0; j < joints; ++j)
    {
      double offset = 0.0;
      std::size_t twitchLeft = 0;
      double twitch[3] = { 0.0, 0.0, 0.0 };
      for (std::size_t p = 0; p < poses; ++p)
      {
        const double draw = unit(random);
        if (twitchLeft == 0 && draw < 0.05)
        {
          twitchLeft = 1 + static_cast<std::size_t>(unit(random) * 3.0);
          for (double& axis : twitch)
          {
            axis = (unit(random) - 0.5) * 0.6;
          }
        }
        else if (draw < 0.06)
        {
          offset += (unit(random) - 0.5) * 0.8; // a jump: the joint stays there
        }
        double* xyz = nullptr;
        if (Positions.size() < poses * joints * 3)
        {
          Positions.resize(poses * joints * 3);
        }
        xyz = Positions.data() + (p * joints + j) * 3;
        for (int axis = 0; axis < 3; ++axis)
        {
          xyz[axis] = std::sin(0.001 * static_cast<double>(p) + static_cast<double>(j + axis)) +
                      offset + (twitchLeft > 0 ? twitch[axis] : 0.0);
        }
        twitchLeft -= twitchLeft > 0 ? 1 : 0;
        const double gap = unit(random);
        if (gap < 0.01)
        {
          xyz[static_cast<int>(unit(random) * 3.0) % 3] = std::numeric_limits<double>::quiet_NaN();
        }
        else if (gap < 0.02)
        {
          xyz[0] = xyz[1] = xyz[2] = 0.0;
        }
      }
    }
  }
};

struct Outcome
{
  std::vector<double> Positions;
  std::vector<std::uint8_t> Labels;
  std::vector<std::uint8_t> Missing;
  jitter::Counts Totals;
  std::vector<std::vector<jitter::Event>> Events; // per block
  jitter::UndoLog Undo;
};

// Blocks of `width` joints, each run on its own; with `ranges` > 0, prepared first in that
// many uneven ranges of poses (the first of them empty, one of a single pose).
Outcome RunInBlocks(const Dirty& recording, const jitter::InPlaceCorrection& correction,
  std::size_t width, std::size_t ranges)
{
  const std::size_t samples = recording.Poses * recording.Joints;
  Outcome out;
  out.Positions = recording.Positions;
  // Whatever a previous correction left: Prepare and Run must overwrite it.
  out.Labels.assign(samples, 3);
  out.Missing.assign(samples, 1);
  std::vector<std::uint8_t> candidates(samples, 1);
  if (ranges > 0)
  {
    std::vector<std::size_t> bounds = { 0, 0, 1 };
    for (std::size_t r = 1; r < ranges; ++r)
    {
      bounds.push_back(1 + (recording.Poses - 1) * r * r / (ranges * ranges));
    }
    bounds.push_back(recording.Poses);
    // The last range first: a range must not read flags another has yet to write.
    for (std::size_t b = bounds.size() - 1; b > 0; --b)
    {
      correction.Prepare(out.Positions.data(), out.Labels.data(), out.Missing.data(),
        candidates.data(), bounds[b - 1], bounds[b]);
    }
  }
  for (std::size_t begin = 0; begin < recording.Joints; begin += width)
  {
    std::vector<jitter::Event>& events = out.Events.emplace_back();
    out.Totals += correction.Run(out.Positions.data(), out.Labels.data(), out.Missing.data(), begin,
      begin + width, &out.Undo, &events, nullptr, ranges > 0 ? candidates.data() : nullptr);
  }
  return out;
}

// Every value the same to the bit, NaN included (NaN == NaN is false).
void ExpectSameBits(const std::vector<double>& actual, const std::vector<double>& expected)
{
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
  {
    ASSERT_EQ(std::memcmp(&actual[i], &expected[i], sizeof(double)), 0)
      << "value " << i << ": " << actual[i] << " and " << expected[i];
  }
}

void ExpectSame(const Outcome& prepared, const Outcome& alone, const Dirty& recording)
{
  ExpectSameBits(prepared.Positions, alone.Positions);
  EXPECT_EQ(prepared.Labels, alone.Labels);
  EXPECT_EQ(prepared.Missing, alone.Missing);
  EXPECT_EQ(prepared.Totals.Twitches, alone.Totals.Twitches);
  EXPECT_EQ(prepared.Totals.Jumps, alone.Totals.Jumps);
  EXPECT_EQ(prepared.Totals.CorrectedPoints, alone.Totals.CorrectedPoints);
  ASSERT_EQ(prepared.Events.size(), alone.Events.size());
  for (std::size_t b = 0; b < alone.Events.size(); ++b)
  {
    ASSERT_EQ(prepared.Events[b].size(), alone.Events[b].size()) << "block " << b;
    for (std::size_t e = 0; e < alone.Events[b].size(); ++e)
    {
      const jitter::Event& x = prepared.Events[b][e];
      const jitter::Event& y = alone.Events[b][e];
      EXPECT_EQ(x.Joint, y.Joint);
      EXPECT_EQ(x.Type, y.Type);
      EXPECT_EQ(x.FirstPose, y.FirstPose);
      EXPECT_EQ(x.LastPose, y.LastPose);
      EXPECT_EQ(x.PeakSpeed, y.PeakSpeed);
    }
  }
  // The originals kept are the input's: both logs put it back.
  std::vector<double> first = prepared.Positions;
  std::vector<double> second = alone.Positions;
  jitter::UndoLog a = prepared.Undo;
  jitter::UndoLog b = alone.Undo;
  a.Restore(first.data());
  b.Restore(second.data());
  for (std::size_t i = 0; i < first.size(); ++i)
  {
    const double input = recording.Positions[i];
    if (std::isnan(input))
    {
      EXPECT_TRUE(std::isnan(first[i]) && std::isnan(second[i])) << i;
      continue;
    }
    ASSERT_EQ(first[i], input) << i;
    ASSERT_EQ(second[i], input) << i;
  }
}

} // namespace

TEST(PreparedCorrection, CandidatesGiveTheSameCorrectionAsEverySampleTested)
{
  const Dirty recording(3000, 13, 20261218u);
  for (const jitter::Method method :
    { jitter::Method::Default, jitter::Method::Pchip, jitter::Method::Cubic })
  {
    for (const bool zeros : { false, true })
    {
      jitter::Parameters parameters;
      parameters.VelocityThreshold = 2.0;
      parameters.Window = 0.1;
      parameters.Unit = jitter::WindowUnit::Seconds;
      parameters.InterpolationMethod = method;
      parameters.TreatZerosAsMissing = zeros;
      const jitter::InPlaceCorrection correction(
        recording.Times.data(), recording.Poses, recording.Joints, parameters);
      const Outcome alone = RunInBlocks(recording, correction, 13, 0);
      ASSERT_GT(alone.Totals.Twitches, 100u);
      ASSERT_GT(alone.Totals.Jumps, 100u);
      for (const std::size_t width : { std::size_t(1), std::size_t(5), std::size_t(13) })
      {
        SCOPED_TRACE(testing::Message() << "method " << static_cast<int>(method) << ", zeros "
                                        << zeros << ", blocks of " << width);
        const Outcome split = RunInBlocks(recording, correction, width, 0);
        const Outcome prepared = RunInBlocks(recording, correction, width, 7);
        ExpectSame(prepared, split, recording);
      }
      // And what the reference correction makes of the whole recording.
      const jitter::Result reference = jitter::Correct(
        { recording.Times.data(), recording.Positions.data(), recording.Poses, recording.Joints },
        parameters);
      const Outcome prepared = RunInBlocks(recording, correction, 4, 3);
      EXPECT_EQ(prepared.Labels, reference.Labels);
      ExpectSameBits(prepared.Positions, reference.Positions);
      EXPECT_EQ(prepared.Totals.CorrectedPoints, reference.Totals.CorrectedPoints);
    }
  }
}

TEST(PreparedCorrection, EachJointsOwnThresholdWindowAndChoiceAreKept)
{
  const Dirty recording(2000, 9, 7u);
  jitter::Parameters parameters;
  parameters.VelocityThreshold = 2.0;
  parameters.Window = 6.0;
  std::vector<jitter::JointSetting> settings(recording.Joints);
  settings[1].Corrected = false;       // left out: never a candidate
  settings[2].VelocityThreshold = 0.5; // far more artifacts
  settings[3].Window = 1.0;            // holds only
  settings[4].VelocityThreshold = 40.0;
  settings[4].Window = 12.0;
  settings[7].Window = 2.0;
  const jitter::InPlaceCorrection correction(
    recording.Times.data(), recording.Poses, recording.Joints, parameters, settings);
  const Outcome alone = RunInBlocks(recording, correction, 9, 0);
  for (const std::size_t width : { std::size_t(1), std::size_t(4), std::size_t(9) })
  {
    SCOPED_TRACE(testing::Message() << "blocks of " << width);
    ExpectSame(RunInBlocks(recording, correction, width, 5),
      RunInBlocks(recording, correction, width, 0), recording);
  }
  // The joint left out is as it came, unlabelled.
  for (std::size_t p = 0; p < recording.Poses; ++p)
  {
    EXPECT_EQ(alone.Labels[p * recording.Joints + 1], 0u);
  }
  EXPECT_GT(alone.Totals.CorrectedPoints, 1000u);
}

TEST(PreparedCorrection, ABlockStoppedPartWayLeavesItsLabelsWhereTheCallerReadsThem)
{
  // A block beside others writes its labels apart while it runs (InPlaceCorrection.cxx):
  // stopped, what it changed must still be known by the caller's labels and log.
  const Dirty recording(20000, 6, 99u);
  jitter::Parameters parameters;
  parameters.VelocityThreshold = 2.0;
  parameters.Window = 6.0;
  const jitter::InPlaceCorrection correction(
    recording.Times.data(), recording.Poses, recording.Joints, parameters);
  const std::size_t samples = recording.Poses * recording.Joints;
  std::vector<double> positions = recording.Positions;
  std::vector<std::uint8_t> labels(samples, 3);
  std::vector<std::uint8_t> missing(samples, 1);
  std::vector<std::uint8_t> candidates(samples, 1);
  correction.Prepare(
    positions.data(), labels.data(), missing.data(), candidates.data(), 0, recording.Poses);
  int reports = 0;
  const jitter::Progress stopSoon([&reports](double) { return ++reports < 3; });
  jitter::UndoLog undo;
  EXPECT_THROW(correction.Run(positions.data(), labels.data(), missing.data(), 2, 5, &undo, nullptr,
                 &stopSoon, candidates.data()),
    jitter::Stopped);
  EXPECT_EQ(reports, 3);
  std::size_t changed = 0;
  std::size_t labelled = 0;
  for (std::size_t p = 0; p < recording.Poses; ++p)
  {
    for (std::size_t j = 0; j < recording.Joints; ++j)
    {
      const std::size_t i = p * recording.Joints + j;
      const bool moved = std::memcmp(&positions[3 * i], &recording.Positions[3 * i], 24) != 0;
      changed += moved ? 1 : 0;
      labelled += jitter::IsChanged(labels[i]) ? 1 : 0;
      if (j < 2 || j >= 5)
      {
        ASSERT_EQ(labels[i], 0u) << "outside the block, pose " << p << " joint " << j;
        ASSERT_FALSE(moved);
      }
      else if (moved)
      {
        ASSERT_TRUE(jitter::IsChanged(labels[i])) << "pose " << p << " joint " << j;
      }
    }
  }
  // Stopped part way: some of the block corrected, not all of what it would be.
  std::vector<double> whole = recording.Positions;
  std::vector<std::uint8_t> wholeLabels(samples, 3);
  std::vector<std::uint8_t> wholeMissing(samples, 1);
  correction.Prepare(
    whole.data(), wholeLabels.data(), wholeMissing.data(), candidates.data(), 0, recording.Poses);
  jitter::UndoLog wholeUndo;
  correction.Run(whole.data(), wholeLabels.data(), wholeMissing.data(), 2, 5, &wholeUndo, nullptr,
    nullptr, candidates.data());
  std::size_t wholeLabelled = 0;
  for (const std::uint8_t label : wholeLabels)
  {
    wholeLabelled += jitter::IsChanged(label) ? 1 : 0;
  }
  EXPECT_GT(changed, 100u);
  EXPECT_GE(labelled, changed);
  EXPECT_LT(labelled, wholeLabelled);
  // And the log puts the input back.
  undo.Restore(positions.data());
  for (std::size_t i = 0; i < positions.size(); ++i)
  {
    ASSERT_EQ(std::memcmp(&positions[i], &recording.Positions[i], sizeof(double)), 0) << i;
  }
}

namespace
{

// As RunInBlocks, with the positions laid out as `layout` says and a Run for each range
// [runs[i], runs[i + 1]) of joints; the outcome's positions are given back pose-major.
Outcome RunLaidOut(const Dirty& recording, jitter::InPlaceCorrection& correction,
  const jitter::PositionLayout& layout, const std::vector<std::size_t>& runs, std::size_t ranges)
{
  const std::size_t samples = recording.Poses * recording.Joints;
  const jitter::PositionLayout poseMajor(recording.Poses, recording.Joints);
  correction.SetLayout(layout);
  std::vector<double> laidOut(recording.Positions.size());
  layout.CopyPoses(poseMajor, recording.Positions.data(), laidOut.data(), 0, recording.Poses);
  Outcome out;
  out.Labels.assign(samples, 3);
  out.Missing.assign(samples, 1);
  std::vector<std::uint8_t> candidates(samples, 1);
  for (std::size_t r = ranges; r > 0; --r)
  {
    correction.Prepare(laidOut.data(), out.Labels.data(), out.Missing.data(), candidates.data(),
      recording.Poses * (r - 1) / ranges, recording.Poses * r / ranges);
  }
  for (std::size_t i = 0; i + 1 < runs.size(); ++i)
  {
    std::vector<jitter::Event>& events = out.Events.emplace_back();
    out.Totals += correction.Run(laidOut.data(), out.Labels.data(), out.Missing.data(), runs[i],
      runs[i + 1], &out.Undo, &events, nullptr, ranges > 0 ? candidates.data() : nullptr);
  }
  out.Positions.resize(laidOut.size());
  poseMajor.CopyPoses(layout, laidOut.data(), out.Positions.data(), 0, recording.Poses);
  // The log puts the input back where the layout keeps it, too.
  jitter::UndoLog undo = out.Undo;
  undo.Restore(laidOut.data(), layout);
  std::vector<double> restored(laidOut.size());
  poseMajor.CopyPoses(layout, laidOut.data(), restored.data(), 0, recording.Poses);
  EXPECT_EQ(std::memcmp(restored.data(), recording.Positions.data(), restored.size() * 8), 0)
    << "the undo log did not put the input back into the blocks";
  return out;
}

} // namespace

TEST(PreparedCorrection, PositionsKeptByBlocksOfJointsGiveTheSameCorrection)
{
  const Dirty recording(3000, 13, 20261222u);
  // Uneven blocks, one of a single joint.
  const jitter::PositionLayout blocks(recording.Poses, std::vector<std::size_t>{ 0, 4, 5, 13 });
  const jitter::PositionLayout poseMajor(recording.Poses, recording.Joints);
  std::vector<jitter::JointSetting> settings(recording.Joints);
  settings[2].VelocityThreshold = 0.5;
  settings[4].Corrected = false;
  settings[9].Window = 1.0;
  for (const jitter::Method method : { jitter::Method::Default, jitter::Method::Pchip,
         jitter::Method::Cubic, jitter::Method::Akima, jitter::Method::Quadratic })
  {
    for (const bool perJoint : { false, true })
    {
      SCOPED_TRACE(
        testing::Message() << "method " << static_cast<int>(method) << ", per joint " << perJoint);
      jitter::Parameters parameters;
      parameters.VelocityThreshold = 2.0;
      parameters.Window = 0.1;
      parameters.Unit = jitter::WindowUnit::Seconds;
      parameters.InterpolationMethod = method;
      jitter::InPlaceCorrection correction(recording.Times.data(), recording.Poses,
        recording.Joints, parameters, perJoint ? settings : std::vector<jitter::JointSetting>{});
      for (const std::size_t ranges : { std::size_t(0), std::size_t(5) })
      {
        // A run for each block, as the filter's threads do.
        const std::vector<std::size_t> byBlock{ 0, 4, 5, 13 };
        const Outcome expected = RunLaidOut(recording, correction, poseMajor, byBlock, ranges);
        ASSERT_GT(expected.Totals.Twitches, 50u);
        ExpectSame(RunLaidOut(recording, correction, blocks, byBlock, ranges), expected, recording);
        // One run over every block, as one thread does: its events in pose then joint
        // order, as one run over pose-major positions lists them.
        const std::vector<std::size_t> whole{ 0, 13 };
        ExpectSame(RunLaidOut(recording, correction, blocks, whole, ranges),
          RunLaidOut(recording, correction, poseMajor, whole, ranges), recording);
        // A run across two blocks, from part way into the first.
        const std::vector<std::size_t> across{ 0, 2, 9, 13 };
        ExpectSame(RunLaidOut(recording, correction, blocks, across, ranges),
          RunLaidOut(recording, correction, poseMajor, across, ranges), recording);
      }
    }
  }
}

TEST(PreparedCorrection, ALayoutOfOtherPosesOrJointsIsRefused)
{
  const Dirty recording(50, 6, 3u);
  jitter::Parameters parameters;
  jitter::InPlaceCorrection correction(
    recording.Times.data(), recording.Poses, recording.Joints, parameters);
  EXPECT_THROW(
    correction.SetLayout(jitter::PositionLayout(49, std::vector<std::size_t>{ 0, 3, 6 })),
    jitter::Error);
  EXPECT_THROW(
    correction.SetLayout(jitter::PositionLayout(50, std::vector<std::size_t>{ 0, 3, 7 })),
    jitter::Error);
  EXPECT_NO_THROW(
    correction.SetLayout(jitter::PositionLayout(50, std::vector<std::size_t>{ 0, 3, 6 })));
}
