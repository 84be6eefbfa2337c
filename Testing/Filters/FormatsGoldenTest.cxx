// SPDX-License-Identifier: BSD-3-Clause
// Every golden case through every format the project writes: the case's input saved as the
// toolbox's JSON, as a folder of JSON frames, as a folder of one-row tables, ... then read
// by the reader and corrected by the filter, gives the corrections of the input itself bit
// for bit, and the reference's totals.
#include "FormatRegistry.h"
#include "GoldenCases.h"
#include "PipelineTestUtilities.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

namespace
{

using jitter_testing::GoldenCase;

using Corrected = jitter_testing::CorrectedFile;

Corrected Correct(const std::string& path, const GoldenCase& c)
{
  return jitter_testing::CorrectFile(path, c);
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Where a format's copy of the recording goes: a file name, a folder or a pattern.
const char* const Targets[] = { "case.json", "case.xlsx", "case.mat", "frames/",
  "tables/pose_*.tsv" };

class FormatsGolden : public ::testing::TestWithParam<GoldenCase>
{
};

TEST_P(FormatsGolden, TheSameRecordingInEveryFormatGivesTheSameCorrections)
{
  const GoldenCase& c = GetParam();
  const Corrected original = Correct(c.Input, c);
  ASSERT_EQ(original.Times.size(), c.Poses);
  EXPECT_EQ(original.Jumps, static_cast<vtkIdType>(c.Jumps));
  EXPECT_EQ(original.Twitches, static_cast<vtkIdType>(c.Twitches));
  const jitter::JointTable table = jitter::ReadJointTableFile(c.Input);
  const jitter_testing::TemporaryFolder folder;
  for (const std::string target : Targets)
  {
    const std::string path = folder.File(target);
    const std::string parent = path.substr(0, path.find_last_of('/'));
    std::filesystem::create_directories(parent);
    jitter::WriteJointTableFile(path, table);
    const Corrected copy = Correct(path.find('*') == std::string::npos ? path : parent, c);
    EXPECT_TRUE(SameBits(copy.Times, original.Times)) << target;
    EXPECT_TRUE(SameBits(copy.Positions, original.Positions)) << target;
    EXPECT_EQ(copy.Jumps, original.Jumps) << target;
    EXPECT_EQ(copy.Twitches, original.Twitches) << target;
    EXPECT_EQ(copy.Points, original.Points) << target;
  }
}

std::string CaseName(const ::testing::TestParamInfo<GoldenCase>& info)
{
  return jitter_testing::TestName(info.param);
}

INSTANTIATE_TEST_SUITE_P(
  EveryCase, FormatsGolden, ::testing::ValuesIn(jitter_testing::GoldenCasesOrNone()), CaseName);

} // namespace
