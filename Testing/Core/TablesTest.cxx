// SPDX-License-Identifier: BSD-3-Clause
// The core's one source of truth for methods, units and labels, and the merge of the
// events of blocks of joints, against values written out by hand.
#include "Events.h"
#include "JitterTypes.h"
#include "Labels.h"
#include "Methods.h"
#include "Units.h"
#include "WorkerThreads.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include <random>

#include <set>
#include <string>
#include <vector>

namespace
{

using jitter::Label;
using jitter::Method;

TEST(MethodTable, ValuesNamesAndInterpolants)
{
  ASSERT_EQ(jitter::NumberOfMethods, 12u);
  // The reference toolbox's spellings, by value, and the short names the command line
  // takes too.
  const char* names[] = { "default", "linear", "cubic", "pchip", "akima", "interp1d_nearest",
    "interp1d_nearest-up", "interp1d_previous", "interp1d_next", "interp1d_zero",
    "interp1d_slinear", "interp1d_quadratic" };
  const char* aliases[] = { nullptr, "interp1d_linear", "interp1d_cubic", nullptr, nullptr,
    "nearest", "nearest-up", "previous", "next", "zero", "slinear", "quadratic" };
  const char* labels[] = { "Default", "Linear", "Cubic", "PCHIP", "Akima", "Nearest", "Nearest Up",
    "Previous", "Next", "Zero", "SLinear", "Quadratic" };
  const jitter::Interpolant kinds[] = { jitter::Interpolant::Linear, jitter::Interpolant::Linear,
    jitter::Interpolant::CubicNotAKnot, jitter::Interpolant::Pchip, jitter::Interpolant::Akima,
    jitter::Interpolant::Nearest, jitter::Interpolant::NearestUp, jitter::Interpolant::Previous,
    jitter::Interpolant::Next, jitter::Interpolant::Zero, jitter::Interpolant::SLinear,
    jitter::Interpolant::Quadratic };
  for (int i = 0; i < 12; ++i)
  {
    const jitter::MethodInfo* entry = jitter::FindMethod(static_cast<Method>(i));
    ASSERT_NE(entry, nullptr) << i;
    EXPECT_EQ(static_cast<int>(entry->Value), i);
    EXPECT_STREQ(entry->Name, names[i]);
    EXPECT_STREQ(entry->Label, labels[i]);
    EXPECT_EQ(entry->Reinterpolates, i != 0) << names[i];
    if (entry->Reinterpolates)
    {
      EXPECT_EQ(entry->Kind, kinds[i]) << names[i];
    }
    EXPECT_EQ(jitter::FindMethod(names[i]), entry);
    if (aliases[i])
    {
      EXPECT_STREQ(entry->Alias, aliases[i]);
      EXPECT_EQ(jitter::FindMethod(aliases[i]), entry);
    }
    else
    {
      EXPECT_EQ(entry->Alias, nullptr);
    }
  }
  EXPECT_EQ(jitter::FindMethod(static_cast<Method>(12)), nullptr);
  EXPECT_EQ(jitter::FindMethod(static_cast<Method>(-1)), nullptr);
  // The command line takes the names exactly as the reference toolbox spells them.
  EXPECT_EQ(jitter::FindMethod("PCHIP"), nullptr);
  EXPECT_EQ(jitter::FindMethod("interp1d_pchip"), nullptr);
  EXPECT_EQ(jitter::FindMethod("spline"), nullptr);
  EXPECT_EQ(jitter::FindMethod(""), nullptr);
  EXPECT_EQ(jitter::MethodChoices(),
    "Default (0), Linear (1), Cubic (2), PCHIP (3), Akima (4), Nearest (5), Nearest Up (6), "
    "Previous (7), Next (8), Zero (9), SLinear (10) or Quadratic (11)");
}

TEST(WindowUnitTable, ValuesAndNames)
{
  ASSERT_EQ(jitter::NumberOfWindowUnits, 3u);
  EXPECT_EQ(jitter::FindWindowUnit("poses")->Value, jitter::WindowUnit::Poses);
  EXPECT_EQ(jitter::FindWindowUnit("s")->Value, jitter::WindowUnit::Seconds);
  EXPECT_EQ(jitter::FindWindowUnit("ms")->Value, jitter::WindowUnit::Milliseconds);
  EXPECT_EQ(jitter::FindWindowUnit("seconds"), nullptr);
  EXPECT_EQ(jitter::FindWindowUnit(static_cast<jitter::WindowUnit>(3)), nullptr);
  EXPECT_EQ(jitter::WindowUnitChoices(), "Poses (0), Seconds (1) or Milliseconds (2)");
}

TEST(LengthUnits, NamesAndFactors)
{
  EXPECT_EQ(jitter::MetresPerUnit("m"), 1.0);
  EXPECT_EQ(jitter::MetresPerUnit("CM"), 0.01);
  EXPECT_EQ(jitter::MetresPerUnit(" millimetres "), 0.001);
  EXPECT_EQ(jitter::MetresPerUnit("inch"), 0.0);
  EXPECT_EQ(jitter::CanonicalLengthUnit("Meters"), "m");
  EXPECT_EQ(jitter::CanonicalLengthUnit("furlong"), "");
}

TEST(LengthUnits, ChoiceOfTheFilterAndTheCommandLine)
{
  double factor = -1.0;
  EXPECT_EQ(jitter::ResolveLengthUnit(0, "", factor), "");
  EXPECT_EQ(factor, 1.0); // no unit in the data: metres
  EXPECT_EQ(jitter::ResolveLengthUnit(0, "mm", factor), "");
  EXPECT_EQ(factor, 0.001);
  EXPECT_EQ(jitter::ResolveLengthUnit(2, "mm", factor), ""); // an explicit choice wins
  EXPECT_EQ(factor, 0.01);
  EXPECT_EQ(jitter::ResolveLengthUnit(1, "furlong", factor), "");
  EXPECT_EQ(factor, 1.0);
  EXPECT_EQ(jitter::ResolveLengthUnit(0, "furlong", factor),
    "the input's LengthUnit field data is 'furlong', not one of m, cm or mm; set LengthUnit "
    "explicitly");
  EXPECT_EQ(jitter::ResolveLengthUnit(4, "", factor),
    "LengthUnit must be 0 (Auto), 1 (Meters), 2 (Centimeters) or 3 (Millimeters), got 4");
  EXPECT_NE(jitter::ResolveLengthUnit(-1, "", factor).find("got -1"), std::string::npos);
}

TEST(Labels, WhatEachSaysOfASample)
{
  const auto u = [](Label l) { return static_cast<std::uint8_t>(l); };
  EXPECT_FALSE(jitter::IsInterpolated(u(Label::None)));
  EXPECT_TRUE(jitter::IsInterpolated(u(Label::Twitch)));
  EXPECT_TRUE(jitter::IsInterpolated(u(Label::Jump)));
  EXPECT_FALSE(jitter::IsInterpolated(u(Label::Held)));
  EXPECT_FALSE(jitter::IsInterpolated(u(Label::Detected)));
  EXPECT_FALSE(jitter::IsChanged(u(Label::None)));
  EXPECT_TRUE(jitter::IsChanged(u(Label::Twitch)));
  EXPECT_TRUE(jitter::IsChanged(u(Label::Jump)));
  EXPECT_TRUE(jitter::IsChanged(u(Label::Held)));
  EXPECT_FALSE(jitter::IsChanged(u(Label::Detected)));
  EXPECT_STREQ(jitter::LabelName(Label::None), "none");
  EXPECT_STREQ(jitter::LabelName(Label::Twitch), "twitch");
  EXPECT_STREQ(jitter::LabelName(Label::Jump), "jump");
  EXPECT_STREQ(jitter::LabelName(Label::Held), "held");
  EXPECT_STREQ(jitter::LabelName(Label::Detected), "detected");
  int value = 0;
  for (const Label label : jitter::AllLabels)
  {
    EXPECT_EQ(static_cast<int>(label), value++);
  }
  EXPECT_EQ(value, 5);
}

jitter::Event At(std::size_t pose, std::size_t joint)
{
  jitter::Event e;
  e.FirstPose = pose;
  e.LastPose = pose;
  e.Joint = joint;
  e.Type = Label::Twitch;
  return e;
}

std::vector<std::pair<std::size_t, std::size_t>> PoseJoint(const std::vector<jitter::Event>& events)
{
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const jitter::Event& e : events)
  {
    out.emplace_back(e.FirstPose, e.Joint);
  }
  return out;
}

TEST(MergeEventRuns, PoseThenJointOrderAcrossBlocks)
{
  // Block A holds joints 0-1, block B joints 2-3, each in pose then joint order.
  const std::vector<std::vector<jitter::Event>> runs = {
    { At(1, 0), At(5, 0), At(5, 1) },
    { At(0, 2), At(5, 2), At(9, 3) },
  };
  const std::vector<std::pair<std::size_t, std::size_t>> expected = { { 0, 2 }, { 1, 0 }, { 5, 0 },
    { 5, 1 }, { 5, 2 }, { 9, 3 } };
  EXPECT_EQ(PoseJoint(jitter::MergeEventRuns(runs)), expected);
  // Empty runs (a process or thread without events) change nothing.
  const std::vector<std::vector<jitter::Event>> withEmpty = { {}, runs[0], {}, runs[1], {} };
  EXPECT_EQ(PoseJoint(jitter::MergeEventRuns(withEmpty)), expected);
  EXPECT_TRUE(jitter::MergeEventRuns({}).empty());
  EXPECT_EQ(PoseJoint(jitter::MergeEventRuns({ runs[1] })), PoseJoint(runs[1]));
}

TEST(MergeEventRuns, ManyRunsAsAStableSortByPoseOfTheirConcatenation)
{
  // A run per joint (as a correction on many threads makes them), events at random poses,
  // several per pose in some runs: the merge is the concatenation sorted stably by pose.
  std::mt19937 random(7);
  std::vector<std::vector<jitter::Event>> runs(64);
  std::vector<jitter::Event> concatenated;
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    std::size_t pose = random() % 5;
    for (int k = static_cast<int>(random() % 300); k > 0; --k)
    {
      // Two joints per run from run 32 on: events of one pose, in joint order.
      runs[r].push_back(At(pose, 2 * r));
      if (r >= 32 && random() % 3 == 0)
      {
        runs[r].push_back(At(pose, 2 * r + 1));
      }
      pose += random() % 4;
    }
    concatenated.insert(concatenated.end(), runs[r].begin(), runs[r].end());
  }
  std::stable_sort(concatenated.begin(), concatenated.end(),
    [](const jitter::Event& a, const jitter::Event& b) { return a.FirstPose < b.FirstPose; });
  EXPECT_EQ(PoseJoint(jitter::MergeEventRuns(runs)), PoseJoint(concatenated));
}

TEST(MergeEventRuns, IntoAListThatHeldEventsBefore)
{
  // One, two and three runs with events (a correction on one, two or three threads),
  // merged into a list that held another correction's: only the merge is left in it.
  std::mt19937 random(11);
  std::vector<jitter::Event> merged(5000, At(3, 99));
  for (const std::size_t count : { 1u, 2u, 3u })
  {
    std::vector<std::vector<jitter::Event>> runs(count + 1); // and an empty one
    std::vector<jitter::Event> concatenated;
    for (std::size_t r = 0; r < count; ++r)
    {
      std::size_t pose = random() % 3;
      for (int k = 0; k < 700; ++k)
      {
        runs[r].push_back(At(pose, r));
        pose += random() % 3; // several events of a run at a pose, now and then
      }
      concatenated.insert(concatenated.end(), runs[r].begin(), runs[r].end());
    }
    std::stable_sort(concatenated.begin(), concatenated.end(),
      [](const jitter::Event& a, const jitter::Event& b) { return a.FirstPose < b.FirstPose; });
    jitter::MergeEventRuns(runs, merged);
    EXPECT_EQ(PoseJoint(merged), PoseJoint(concatenated)) << count << " runs";
  }
  jitter::MergeEventRuns({}, merged);
  EXPECT_TRUE(merged.empty());
}

TEST(MergeEventRuns, InPiecesRunInAnyOrderOrAtOnce)
{
  // Two long runs with many events of the same poses in both (the first run's first), and
  // one: merged in pieces by a runner that takes them last first, and by threads, into
  // lists that held more and fewer events before; always the stable sort by pose.
  std::mt19937 random(5);
  const jitter::PieceRunner backwards =
    [](std::size_t pieces, const std::function<void(std::size_t)>& work)
  {
    for (std::size_t p = pieces; p-- > 0;)
    {
      work(p);
    }
  };
  jitter::WorkerThreads threads;
  const jitter::PieceRunner atOnce =
    [&threads](std::size_t pieces, const std::function<void(std::size_t)>& work)
  { threads.Run(pieces, work, 3); };
  for (const std::size_t count : { 1u, 2u })
  {
    for (const std::size_t length : { 40000u, 100001u })
    {
      std::vector<std::vector<jitter::Event>> runs(count);
      std::vector<jitter::Event> concatenated;
      for (std::size_t r = 0; r < count; ++r)
      {
        std::size_t pose = random() % 3;
        for (std::size_t k = 0; k < length + r * 777; ++k)
        {
          runs[r].push_back(At(pose, r));
          pose += random() % 3;
        }
        concatenated.insert(concatenated.end(), runs[r].begin(), runs[r].end());
      }
      std::stable_sort(concatenated.begin(), concatenated.end(),
        [](const jitter::Event& a, const jitter::Event& b) { return a.FirstPose < b.FirstPose; });
      for (const jitter::PieceRunner* runner : { &backwards, &atOnce })
      {
        for (const std::size_t before : { std::size_t(0), std::size_t(3000), 3 * length })
        {
          std::vector<jitter::Event> merged(before, At(3, 99));
          jitter::MergeEventRuns(runs, merged, runner);
          ASSERT_EQ(PoseJoint(merged), PoseJoint(concatenated))
            << count << " runs of " << length << ", " << before << " events before";
        }
      }
    }
  }
}

TEST(Counts, AddUp)
{
  jitter::Counts total{ 1, 2, 3 };
  total += jitter::Counts{ 10, 20, 30 };
  EXPECT_EQ(total.Twitches, 11u);
  EXPECT_EQ(total.Jumps, 22u);
  EXPECT_EQ(total.CorrectedPoints, 33u);
}

} // namespace

namespace
{

TEST(TimeUnits, NamesAndTheToolboxsAutoRule)
{
  ASSERT_EQ(jitter::NumberOfTimeUnits, 4u);
  EXPECT_EQ(jitter::FindTimeUnit("s")->PerSecond, 1.0);
  EXPECT_EQ(jitter::FindTimeUnit("ms")->PerSecond, 1e3);
  EXPECT_EQ(jitter::FindTimeUnit("us")->PerSecond, 1e6);
  EXPECT_EQ(jitter::FindTimeUnit("100ns")->PerSecond, 1e7);
  EXPECT_STREQ(jitter::FindTimeUnit("100ns")->Label, "100 Nanoseconds");
  EXPECT_EQ(jitter::FindTimeUnit("auto"), nullptr); // a choice, not a unit
  EXPECT_EQ(jitter::FindTimeUnit("sec"), nullptr);
  const auto detect = [](std::vector<double> t)
  { return std::string(jitter::DetectTimeUnit(t.data(), t.size()).Name); };
  EXPECT_EQ(detect({ 0.0, 0.0333 }), "s");
  EXPECT_EQ(detect({ 10.0, 10.999 }), "s");
  EXPECT_EQ(detect({ 0.0, 1.0 }), "ms"); // 1 Hz in seconds reads as milliseconds
  EXPECT_EQ(detect({ 5.0, 38.0, 100.0 }), "ms");
  EXPECT_EQ(detect({ 0.0, 999.99 }), "ms");
  EXPECT_EQ(detect({ 0.0, 1000.0 }), "100ns");
  EXPECT_EQ(detect({ 1.3e17, 1.3e17 + 333333 }), "100ns");
  EXPECT_EQ(detect({ 42.0 }), "s"); // a single pose
  EXPECT_EQ(detect({}), "s");
}

} // namespace
