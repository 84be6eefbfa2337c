// SPDX-License-Identifier: BSD-3-Clause
// Per-joint thresholds and windows, and joints left out: each joint corrected with its own
// parameters gives, joint for joint, the reference's output for those parameters (golden
// cases of the same recording composed joint by joint); settings that repeat the
// recording's parameters change nothing, to the bit.
#include "FormatRegistry.h"
#include "GoldenCases.h"
#include "JitterError.h"
#include "ReferenceCorrection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

namespace
{

using jitter_testing::GoldenCase;

jitter::RecordingView ViewOf(const jitter::JointTable& table)
{
  return { table.Times.data(), table.Positions.data(), table.Poses(), table.Joints() };
}

jitter::Parameters ParametersOf(const GoldenCase& c)
{
  jitter::Parameters parameters;
  parameters.VelocityThreshold = c.VelocityThreshold;
  parameters.Window = c.Window;
  parameters.Unit = c.WindowUnit == "poses" ? jitter::WindowUnit::Poses
                    : c.WindowUnit == "s"   ? jitter::WindowUnit::Seconds
                                            : jitter::WindowUnit::Milliseconds;
  return parameters;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The default-method cases in poses, by recording: several thresholds and windows of the
// same input, which one run can give joint by joint.
std::map<std::string, std::vector<GoldenCase>> ComposableCases()
{
  std::map<std::string, std::vector<GoldenCase>> byInput;
  for (const GoldenCase& c : jitter_testing::LoadGoldenCases("default"))
  {
    if (c.WindowUnit == "poses")
    {
      byInput[c.Input].push_back(c);
    }
  }
  return byInput;
}

TEST(JointSettings, EachJointWithItsOwnParametersIsTheReferenceRunWithThem)
{
  const auto byInput = ComposableCases();
  ASSERT_EQ(byInput.size(), 2u); // the steady and the variable recording
  for (const auto& [input, cases] : byInput)
  {
    ASSERT_GE(cases.size(), 3u) << input;
    const jitter::JointTable table = jitter::ReadJointTableFile(input);
    // Joint j takes the parameters of case j % n; the recording's are those of none.
    std::vector<jitter::JointSetting> settings(table.Joints());
    for (std::size_t j = 0; j < table.Joints(); ++j)
    {
      settings[j].VelocityThreshold = cases[j % cases.size()].VelocityThreshold;
      settings[j].Window = cases[j % cases.size()].Window;
    }
    jitter::Parameters recording;
    recording.VelocityThreshold = 7.0;
    recording.Window = 9;
    const jitter::Result result = jitter::Correct(ViewOf(table), recording, settings);
    std::size_t corrected = 0;
    for (std::size_t c = 0; c < cases.size(); ++c)
    {
      const jitter::JointTable expected = jitter::ReadJointTableFile(cases[c].Expected);
      const jitter::Result alone = jitter::Correct(ViewOf(table), ParametersOf(cases[c]));
      for (std::size_t j = c; j < table.Joints(); j += cases.size())
      {
        for (std::size_t p = 0; p < table.Poses(); ++p)
        {
          const std::size_t sample = p * table.Joints() + j;
          for (int a = 0; a < 3; ++a)
          {
            ASSERT_NEAR(result.Positions[sample * 3 + a], expected.Positions[sample * 3 + a], 1e-9)
              << cases[c].Name << " joint " << j << " pose " << p;
            // ... and to the bit what the whole run with those parameters gives that joint.
            ASSERT_EQ(std::memcmp(&result.Positions[sample * 3 + a],
                        &alone.Positions[sample * 3 + a], sizeof(double)),
              0);
          }
          ASSERT_EQ(result.Labels[sample], alone.Labels[sample]);
          corrected += result.Labels[sample] == 1 || result.Labels[sample] == 2;
        }
      }
    }
    EXPECT_EQ(result.Totals.CorrectedPoints, corrected) << input;
    EXPECT_GT(corrected, 0u) << input;
  }
}

TEST(JointSettings, SettingsThatRepeatTheParametersChangeNothing)
{
  for (const GoldenCase& c : jitter_testing::LoadGoldenCases())
  {
    const jitter::JointTable table = jitter::ReadJointTableFile(c.Input);
    jitter::Parameters parameters = ParametersOf(c);
    const jitter::Result plain = jitter::Correct(ViewOf(table), parameters);
    std::vector<jitter::JointSetting> empty(table.Joints());
    std::vector<jitter::JointSetting> same(table.Joints());
    for (jitter::JointSetting& s : same)
    {
      s.VelocityThreshold = parameters.VelocityThreshold;
      s.Window = parameters.Window;
    }
    for (const auto* settings : { &empty, &same })
    {
      const jitter::Result result = jitter::Correct(ViewOf(table), parameters, *settings);
      EXPECT_TRUE(SameBits(result.Positions, plain.Positions)) << c.Name;
      EXPECT_EQ(result.Labels, plain.Labels) << c.Name;
      EXPECT_EQ(result.Totals.Jumps, plain.Totals.Jumps) << c.Name;
      EXPECT_EQ(result.Totals.Twitches, plain.Totals.Twitches) << c.Name;
    }
  }
}

TEST(JointSettings, AJointLeftOutPassesThroughUnchangedAndUnlabelled)
{
  const GoldenCase c = jitter_testing::LoadGoldenCases("default").front();
  const jitter::JointTable table = jitter::ReadJointTableFile(c.Input);
  const jitter::Parameters parameters = ParametersOf(c);
  const jitter::Result all = jitter::Correct(ViewOf(table), parameters);
  std::vector<jitter::JointSetting> settings(table.Joints());
  settings[0].Corrected = false;
  settings[2].Corrected = false;
  const jitter::Result some = jitter::Correct(ViewOf(table), parameters, settings);
  std::size_t leftOut = 0;
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    for (std::size_t j = 0; j < table.Joints(); ++j)
    {
      const std::size_t sample = p * table.Joints() + j;
      const bool out = j == 0 || j == 2;
      const std::vector<double>& want = out ? table.Positions : all.Positions;
      for (int a = 0; a < 3; ++a)
      {
        ASSERT_EQ(some.Positions[sample * 3 + a], want[sample * 3 + a]) << j << " " << p;
      }
      ASSERT_EQ(some.Labels[sample], out ? 0 : all.Labels[sample]);
      leftOut += out && (all.Labels[sample] == 1 || all.Labels[sample] == 2);
    }
  }
  EXPECT_GT(leftOut, 0u); // the joints left out had artifacts to correct
  EXPECT_EQ(some.Totals.CorrectedPoints + leftOut, all.Totals.CorrectedPoints);
}

TEST(JointSettings, AJointsBadParametersAreAnErrorNamingIt)
{
  const GoldenCase c = jitter_testing::LoadGoldenCases("default").front();
  const jitter::JointTable table = jitter::ReadJointTableFile(c.Input);
  std::vector<jitter::JointSetting> settings(table.Joints());
  settings[3].VelocityThreshold = -2.0;
  try
  {
    jitter::Correct(ViewOf(table), ParametersOf(c), settings);
    ADD_FAILURE() << "corrected";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what()).rfind("joint 3: VelocityThreshold must be", 0), 0u)
      << error.what();
  }
  settings[3] = jitter::JointSetting();
  settings[1].Window = 2.5; // not a whole number of poses
  EXPECT_THROW(jitter::Correct(ViewOf(table), ParametersOf(c), settings), jitter::Error);
  settings.pop_back();
  EXPECT_THROW(jitter::Correct(ViewOf(table), ParametersOf(c), settings), jitter::Error);
}

} // namespace
