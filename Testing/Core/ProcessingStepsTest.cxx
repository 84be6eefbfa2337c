// SPDX-License-Identifier: BSD-3-Clause
// The record of a correction in the reference toolbox's syntax: Python's float repr, the
// entry of correct_jitter(), and appending it to a processing_steps list, against values
// Python itself prints.
#include "ProcessingSteps.h"
#include "JitterError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

namespace
{

TEST(ProcessingSteps, PythonFloatIsPythonsRepr)
{
  // repr() of each value in CPython 3.
  const std::pair<double, const char*> cases[] = { { 1.0, "1.0" }, { 0.1, "0.1" },
    { 1e-05, "1e-05" }, { 0.0001, "0.0001" }, { 1e16, "1e+16" }, { 123.456, "123.456" },
    { 1234567890123456.0, "1234567890123456.0" }, { 0.1 + 0.2, "0.30000000000000004" },
    { -2.5, "-2.5" }, { 1.5e-7, "1.5e-07" }, { 1.7976931348623157e308, "1.7976931348623157e+308" },
    { 5e-324, "5e-324" }, { 0.0, "0.0" }, { -0.0, "-0.0" }, { 100.0, "100.0" },
    { 1e15, "1000000000000000.0" }, { 0.033, "0.033" },
    { 9999999999999998.0, "9999999999999998.0" }, { 2.5e22, "2.5e+22" }, { 1e100, "1e+100" } };
  for (const auto& [value, text] : cases)
  {
    EXPECT_EQ(jitter::PythonFloat(value), text) << value;
  }
}

TEST(ProcessingSteps, PythonFloatReadsBackToTheSameValue)
{
  std::mt19937_64 random(7);
  std::uniform_int_distribution<int> exponents(-30, 30);
  std::uniform_real_distribution<double> mantissas(-10.0, 10.0);
  for (int i = 0; i < 20000; ++i)
  {
    const double value = std::ldexp(mantissas(random), exponents(random));
    const std::string text = jitter::PythonFloat(value);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;
  }
}

TEST(ProcessingSteps, EntryOfTheDefaults)
{
  EXPECT_EQ(jitter::CorrectionStep(jitter::Parameters()),
    "{'processing_type': 'correct_jitter', 'velocity_threshold': 1.0, 'window': 5, "
    "'window_unit': 'poses', 'method': 'default', 'correct_twitches': True, "
    "'correct_jumps': True}");
}

TEST(ProcessingSteps, WindowInSecondsOrMillisecondsIsWrittenInSeconds)
{
  jitter::Parameters parameters;
  parameters.VelocityThreshold = 0.25;
  parameters.Window = 100.0;
  parameters.Unit = jitter::WindowUnit::Milliseconds;
  parameters.InterpolationMethod = jitter::Method::Quadratic;
  parameters.CorrectTwitches = false;
  EXPECT_EQ(jitter::CorrectionStep(parameters),
    "{'processing_type': 'correct_jitter', 'velocity_threshold': 0.25, 'window': 0.1, "
    "'window_unit': 's', 'method': 'interp1d_quadratic', 'correct_twitches': False, "
    "'correct_jumps': True}");

  parameters.Unit = jitter::WindowUnit::Seconds;
  parameters.Window = 2.0;
  parameters.InterpolationMethod = jitter::Method::NearestUp;
  parameters.CorrectTwitches = true;
  parameters.CorrectJumps = false;
  EXPECT_EQ(jitter::CorrectionStep(parameters),
    "{'processing_type': 'correct_jitter', 'velocity_threshold': 0.25, 'window': 2.0, "
    "'window_unit': 's', 'method': 'interp1d_nearest-up', 'correct_twitches': True, "
    "'correct_jumps': False}");
}

TEST(ProcessingSteps, MethodsAreNamedAsTheToolboxNamesThem)
{
  jitter::Parameters parameters;
  const std::pair<jitter::Method, const char*> methods[] = { { jitter::Method::Linear,
                                                               "'method': 'linear'" },
    { jitter::Method::Cubic, "'method': 'cubic'" }, { jitter::Method::Pchip, "'method': 'pchip'" },
    { jitter::Method::Akima, "'method': 'akima'" },
    { jitter::Method::Zero, "'method': 'interp1d_zero'" } };
  for (const auto& [method, text] : methods)
  {
    parameters.InterpolationMethod = method;
    EXPECT_NE(jitter::CorrectionStep(parameters).find(text), std::string::npos) << text;
  }
}

TEST(ProcessingSteps, AppendToNoneEmptyAndExistingLists)
{
  const std::string entry = "{'processing_type': 'correct_jitter'}";
  EXPECT_EQ(jitter::AppendProcessingStep("", entry), "[" + entry + "]");
  EXPECT_EQ(jitter::AppendProcessingStep("  ", entry), "[" + entry + "]");
  EXPECT_EQ(jitter::AppendProcessingStep("[]", entry), "[" + entry + "]");
  EXPECT_EQ(jitter::AppendProcessingStep("[ ]", entry), "[" + entry + "]");
  EXPECT_EQ(jitter::AppendProcessingStep("[{'processing_type': 'trim', 'start': 0.5}]", entry),
    "[{'processing_type': 'trim', 'start': 0.5}, " + entry + "]");
  // A second correction appends a second entry.
  EXPECT_EQ(jitter::AppendProcessingStep(jitter::AppendProcessingStep("[]", entry), entry),
    "[" + entry + ", " + entry + "]");
}

TEST(ProcessingSteps, AValueThatIsNotAListIsRefused)
{
  for (const char* value : { "none", "{'a': 1}", "[", "]", "[{'a': 1}" })
  {
    try
    {
      jitter::AppendProcessingStep(value, "{}");
      ADD_FAILURE() << value << " was taken for a list";
    }
    catch (const jitter::Error& error)
    {
      EXPECT_NE(std::string(error.what()).find(value), std::string::npos) << error.what();
    }
  }
}

} // namespace
