// SPDX-License-Identifier: BSD-3-Clause
// Compiled into every test program that runs the reference cases: when they cannot be read,
// the suites instantiated from them are empty, and this test says why.
#include "GoldenCases.h"

#include <gtest/gtest.h>

#include <fstream>

TEST(ReferenceData, CasesAreReadable)
{
  std::vector<jitter_testing::GoldenCase> cases;
  try
  {
    cases = jitter_testing::LoadGoldenCases();
  }
  catch (const std::exception& error)
  {
    FAIL() << error.what();
  }
  EXPECT_GE(cases.size(), 36u); // 18 of cases.json, 18 of cases-interp1d.json
  for (const auto& c : cases)
  {
    EXPECT_TRUE(std::ifstream(c.Input).good()) << c.Input;
    EXPECT_TRUE(std::ifstream(c.Expected).good()) << c.Expected;
  }
}
