// SPDX-License-Identifier: BSD-3-Clause
// Where each sample's position is, pose-major or by blocks of joints: every sample has a
// place of its own, each block's rows are contiguous, and copies between layouts and of a
// pose give the values back.
#include "PositionLayout.h"
#include "JitterError.h"
#include "Speeds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace
{

// Pose p, joint j, axis a holds 1000 p + 10 j + a: every value tells where it belongs.
std::vector<double> Numbered(std::size_t poses, std::size_t joints)
{
  std::vector<double> values(poses * joints * 3);
  for (std::size_t p = 0; p < poses; ++p)
  {
    for (std::size_t j = 0; j < joints; ++j)
    {
      for (std::size_t a = 0; a < 3; ++a)
      {
        values[(p * joints + j) * 3 + a] = 1000.0 * p + 10.0 * j + a;
      }
    }
  }
  return values;
}

} // namespace

TEST(PositionLayout, PoseMajorIsTheRowsOfEveryJoint)
{
  const jitter::PositionLayout layout(7, 5);
  EXPECT_TRUE(layout.IsPoseMajor());
  EXPECT_EQ(layout.Blocks(), 1u);
  EXPECT_EQ(layout.Joints(), 5u);
  for (std::size_t p = 0; p < 7; ++p)
  {
    for (std::size_t j = 0; j < 5; ++j)
    {
      EXPECT_EQ(layout.Offset(p, j), (p * 5 + j) * 3);
    }
  }
}

TEST(PositionLayout, EachBlockKeepsItsJointsTogetherAcrossThePoses)
{
  const std::size_t poses = 6;
  const jitter::PositionLayout layout(poses, std::vector<std::size_t>{ 0, 2, 3, 7 });
  EXPECT_FALSE(layout.IsPoseMajor());
  EXPECT_EQ(layout.Blocks(), 3u);
  EXPECT_EQ(layout.Joints(), 7u);
  EXPECT_EQ(layout.BlockOf(0), 0u);
  EXPECT_EQ(layout.BlockOf(1), 0u);
  EXPECT_EQ(layout.BlockOf(2), 1u);
  EXPECT_EQ(layout.BlockOf(6), 2u);
  // Block 0: 2 joints a row, from 0; block 1: 1 joint, from 6 poses x 2 joints; block 2 after.
  EXPECT_EQ(layout.Offset(0, 0), 0u);
  EXPECT_EQ(layout.Offset(0, 1), 3u);
  EXPECT_EQ(layout.Offset(1, 0), 6u);
  EXPECT_EQ(layout.Offset(0, 2), poses * 2 * 3);
  EXPECT_EQ(layout.Offset(1, 2), poses * 2 * 3 + 3);
  EXPECT_EQ(layout.Offset(0, 3), poses * 3 * 3);
  EXPECT_EQ(layout.Offset(5, 6), poses * 7 * 3 - 3);
  // Every sample a place of its own, the places filling the array.
  std::vector<int> used(poses * 7, 0);
  for (std::size_t p = 0; p < poses; ++p)
  {
    for (std::size_t j = 0; j < 7; ++j)
    {
      const std::size_t offset = layout.Offset(p, j);
      ASSERT_EQ(offset % 3, 0u);
      ++used.at(offset / 3);
      // The block's rows, indexed by the recording's joint numbers, lead to the same place.
      std::vector<double> array(poses * 7 * 3);
      EXPECT_EQ(layout.Rows(array.data(), layout.BlockOf(j)).At(p, j), array.data() + offset);
    }
  }
  for (const int count : used)
  {
    EXPECT_EQ(count, 1);
  }
  // Every block's rows at once, in block order: each leads to its block's joints.
  std::vector<double> array(poses * 7 * 3);
  const std::vector<jitter::PositionRows> rows = layout.EveryBlockRows(array.data());
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t j = 0; j < 7; ++j)
  {
    const jitter::PositionRows& block = rows[layout.BlockOf(j)];
    EXPECT_EQ(block.At(5, j), array.data() + layout.Offset(5, j));
  }
}

TEST(PositionLayout, BlocksAreAsEvenAsTheJointsAllow)
{
  const jitter::PositionLayout two = jitter::PositionLayout::InBlocks(10, 64, 2);
  EXPECT_EQ(two.BlockBounds(), (std::vector<std::size_t>{ 0, 32, 64 }));
  const jitter::PositionLayout three = jitter::PositionLayout::InBlocks(10, 7, 3);
  EXPECT_EQ(three.BlockBounds(), (std::vector<std::size_t>{ 0, 2, 4, 7 }));
  // No more blocks than joints; one block is pose-major.
  EXPECT_EQ(jitter::PositionLayout::InBlocks(10, 2, 8).Blocks(), 2u);
  EXPECT_TRUE(jitter::PositionLayout::InBlocks(10, 64, 1).IsPoseMajor());
  EXPECT_TRUE(jitter::PositionLayout::InBlocks(10, 1, 2).IsPoseMajor());
  EXPECT_TRUE(jitter::PositionLayout::InBlocks(10, 0, 2).IsPoseMajor());
}

TEST(PositionLayout, BoundsThatDoNotStartAtZeroOrGoBackAreRefused)
{
  EXPECT_THROW(jitter::PositionLayout(3, std::vector<std::size_t>{ 1, 4 }), jitter::Error);
  EXPECT_THROW(jitter::PositionLayout(3, std::vector<std::size_t>{ 0, 4, 2 }), jitter::Error);
  EXPECT_THROW(jitter::PositionLayout(3, std::vector<std::size_t>{ 0 }), jitter::Error);
}

TEST(PositionLayout, CopiesBetweenLayoutsAndOfAPoseGiveTheValuesBack)
{
  const std::size_t poses = 9;
  const std::size_t joints = 8;
  const std::vector<double> rows = Numbered(poses, joints);
  const jitter::PositionLayout poseMajor(poses, joints);
  const jitter::PositionLayout blocks(poses, std::vector<std::size_t>{ 0, 3, 8 });
  const jitter::PositionLayout others(poses, std::vector<std::size_t>{ 0, 1, 5, 6, 8 });

  std::vector<double> laidOut(rows.size(), -1.0);
  // In two ranges of poses, as threads copy.
  blocks.CopyPoses(poseMajor, rows.data(), laidOut.data(), 0, 4);
  blocks.CopyPoses(poseMajor, rows.data(), laidOut.data(), 4, poses);
  for (std::size_t p = 0; p < poses; ++p)
  {
    for (std::size_t j = 0; j < joints; ++j)
    {
      EXPECT_EQ(laidOut[blocks.Offset(p, j) + 2], 1000.0 * p + 10.0 * j + 2);
    }
  }
  // From one set of blocks to another, and back to rows.
  std::vector<double> reblocked(rows.size(), -1.0);
  others.CopyPoses(blocks, laidOut.data(), reblocked.data(), 0, poses);
  std::vector<double> back(rows.size(), -1.0);
  poseMajor.CopyPoses(others, reblocked.data(), back.data(), 0, poses);
  EXPECT_EQ(back, rows);

  // A pose out, and a pose in.
  std::vector<double> pose(joints * 3);
  blocks.CopyPose(laidOut.data(), 5, pose.data());
  EXPECT_TRUE(std::equal(pose.begin(), pose.end(), rows.begin() + 5 * joints * 3));
  std::vector<double> changed(joints * 3);
  std::iota(changed.begin(), changed.end(), -100.0);
  blocks.SetPose(laidOut.data(), 2, changed.data());
  blocks.CopyPose(laidOut.data(), 2, pose.data());
  EXPECT_EQ(pose, changed);
  blocks.CopyPose(laidOut.data(), 3, pose.data());
  EXPECT_TRUE(std::equal(pose.begin(), pose.end(), rows.begin() + 3 * joints * 3));

  // Another recording's shape is refused.
  const jitter::PositionLayout shorter(poses - 1, joints);
  EXPECT_THROW(blocks.CopyPoses(shorter, rows.data(), laidOut.data(), 0, 1), jitter::Error);
}

TEST(PositionLayout, SpeedsAtAPoseAreTheSameInEveryLayout)
{
  const std::size_t poses = 5;
  const std::size_t joints = 6;
  std::vector<double> rows = Numbered(poses, joints);
  rows[(3 * joints + 4) * 3 + 1] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> times{ 0.0, 0.5, 1.0, 2.0, 2.25 };
  std::vector<std::uint8_t> missing(poses * joints, 0);
  missing[3 * joints + 4] = 1;
  const jitter::PositionLayout poseMajor(poses, joints);
  const jitter::PositionLayout blocks(poses, std::vector<std::size_t>{ 0, 4, 6 });
  std::vector<double> laidOut(rows.size());
  blocks.CopyPoses(poseMajor, rows.data(), laidOut.data(), 0, poses);
  for (std::size_t p = 0; p < poses; ++p)
  {
    std::vector<double> expected(joints);
    std::vector<double> actual(joints);
    jitter::ComputeSpeeds(
      times.data(), joints, rows.data(), missing.data(), 0.001, p, expected.data());
    jitter::ComputeSpeeds(
      times.data(), blocks, laidOut.data(), missing.data(), 0.001, p, actual.data());
    for (std::size_t j = 0; j < joints; ++j)
    {
      if (std::isnan(expected[j]))
      {
        EXPECT_TRUE(std::isnan(actual[j]));
        continue;
      }
      EXPECT_EQ(actual[j], expected[j]) << "pose " << p << " joint " << j;
    }
  }
  // Hand-computed: a joint moves 1000 units (1 m at 0.001 m a unit) a pose in each axis
  // direction's first coordinate, so sqrt(3) m over the step's time.
  std::vector<double> speeds(joints);
  jitter::ComputeSpeeds(
    times.data(), blocks, laidOut.data(), missing.data(), 0.001, 1, speeds.data());
  EXPECT_DOUBLE_EQ(speeds[5], std::sqrt(3.0) / 0.5);
  jitter::ComputeSpeeds(
    times.data(), blocks, laidOut.data(), missing.data(), 0.001, 0, speeds.data());
  EXPECT_EQ(speeds[0], 0.0);
}
