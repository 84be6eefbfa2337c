// SPDX-License-Identifier: BSD-3-Clause
// The core against the reference toolbox's own outputs: every golden case whose method
// whatever its method, positions within 1e-9 m and the three counts equal.
#include "GoldenCases.h"
#include "FormatRegistry.h"
#include "ReferenceCorrection.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using jitter_testing::GoldenCase;

jitter::WindowUnit UnitOf(const std::string& unit)
{
  if (unit == "poses")
  {
    return jitter::WindowUnit::Poses;
  }
  if (unit == "s")
  {
    return jitter::WindowUnit::Seconds;
  }
  if (unit == "ms")
  {
    return jitter::WindowUnit::Milliseconds;
  }
  throw std::runtime_error("unknown window unit " + unit);
}

jitter::Method MethodOf(const std::string& method)
{
  // As the reference toolbox spells them, by value; interp1d_linear and interp1d_cubic
  // are the linear and cubic methods.
  const char* const names[] = { "default", "linear", "cubic", "pchip", "akima", "interp1d_nearest",
    "interp1d_nearest-up", "interp1d_previous", "interp1d_next", "interp1d_zero",
    "interp1d_slinear", "interp1d_quadratic" };
  const std::string name = method == "interp1d_linear"  ? "linear"
                           : method == "interp1d_cubic" ? "cubic"
                                                        : method;
  for (int m = 0; m < 12; ++m)
  {
    if (name == names[m])
    {
      return static_cast<jitter::Method>(m);
    }
  }
  throw std::runtime_error("unknown method " + method);
}

class GoldenCaseTest : public ::testing::TestWithParam<GoldenCase>
{
};

TEST_P(GoldenCaseTest, MatchesReferenceOutput)
{
  const GoldenCase& c = GetParam();
  const jitter::JointTable input = jitter::ReadJointTableFile(c.Input);
  const jitter::JointTable expected = jitter::ReadJointTableFile(c.Expected);
  ASSERT_EQ(input.Poses(), c.Poses);
  ASSERT_EQ(input.Joints(), c.Joints);
  ASSERT_EQ(expected.Poses(), c.Poses);
  ASSERT_EQ(expected.JointNames, input.JointNames);

  jitter::Parameters parameters;
  parameters.VelocityThreshold = c.VelocityThreshold;
  parameters.Window = c.Window;
  parameters.Unit = UnitOf(c.WindowUnit);
  parameters.InterpolationMethod = MethodOf(c.Method);
  jitter::RecordingView recording{ input.Times.data(), input.Positions.data(), input.Poses(),
    input.Joints() };
  const jitter::Result result = jitter::Correct(recording, parameters);

  EXPECT_EQ(result.Totals.Jumps, c.Jumps);
  EXPECT_EQ(result.Totals.Twitches, c.Twitches);
  EXPECT_EQ(result.Totals.CorrectedPoints, c.CorrectedPoints);

  ASSERT_EQ(result.Positions.size(), expected.Positions.size());
  std::size_t mismatches = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.Positions.size(); ++i)
  {
    const double error = std::fabs(result.Positions[i] - expected.Positions[i]);
    worst = std::max(worst, error);
    if (!(error <= 1e-9) && mismatches++ < 5)
    {
      const std::size_t pose = i / (3 * input.Joints());
      const std::size_t joint = (i / 3) % input.Joints();
      ADD_FAILURE() << "pose " << pose << " joint " << input.JointNames[joint] << " axis " << i % 3
                    << ": got " << result.Positions[i] << ", expected " << expected.Positions[i];
    }
  }
  EXPECT_EQ(mismatches, 0u) << "largest difference " << worst << " m";

  // The labels agree with the counts: every corrected sample is a twitch or a jump.
  std::size_t labelled = 0;
  for (const auto label : result.Labels)
  {
    labelled += label == 1 || label == 2;
  }
  EXPECT_EQ(labelled, c.CorrectedPoints);
}

std::string CaseName(const ::testing::TestParamInfo<GoldenCase>& info)
{
  return jitter_testing::TestName(info.param);
}

INSTANTIATE_TEST_SUITE_P(
  AllMethods, GoldenCaseTest, ::testing::ValuesIn(jitter_testing::GoldenCasesOrNone()), CaseName);

} // namespace
