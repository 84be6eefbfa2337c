// SPDX-License-Identifier: BSD-3-Clause
// C3D through the VTK classes: the reader, the filter and the writer, as ParaView, pvpython
// and jitter-correct use them. The same recording as a table and as a C3D gives the same
// corrections; a corrected C3D is its source with only the corrected samples changed.
#include "C3dRecipe.h"
#include "FileContents.h"
#include "FormatRegistry.h"
#include "GoldenCases.h"
#include "PipelineTestUtilities.h"
#include "TemporaryFolder.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointArrays.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

namespace
{

using jitter_testing::GoldenCase;

std::string SampleFile(const char* name)
{
  return std::string(JITTER_DATA_DIR) + "/" + name;
}

using Corrected = jitter_testing::CorrectedFile;

Corrected Correct(const std::string& path, const GoldenCase& c, std::size_t poses)
{
  Corrected result = jitter_testing::CorrectFile(path, c);
  EXPECT_EQ(result.Times.size(), poses) << path;
  return result;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The frame rate of a table whose timestamps are at one; 0 for any other.
double OneFrameRate(const jitter::JointTable& table)
{
  const double rate =
    static_cast<double>(table.Poses() - 1) / (table.Times.back() - table.Times[0]);
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    if (!(std::fabs(table.Times[p] - static_cast<double>(p) / rate) <= 1e-9))
    {
      return 0.0;
    }
  }
  return rate;
}

// The golden cases whose input C3D can hold: timestamps at one frame rate. None when the
// cases cannot be read (ReferenceData.CasesAreReadable says why).
std::vector<GoldenCase> OneRateCases()
{
  std::vector<GoldenCase> cases;
  try
  {
    for (const GoldenCase& c : jitter_testing::LoadGoldenCases())
    {
      if (OneFrameRate(jitter::ReadJointTableFile(c.Input)) > 0)
      {
        cases.push_back(c);
      }
    }
  }
  catch (const std::exception&)
  {
    cases.clear();
  }
  return cases;
}

class C3dGolden : public ::testing::TestWithParam<GoldenCase>
{
};

// The golden inputs at one frame rate, as C3D (float storage, metres) and as a table of the
// same 32-bit values: the same corrections, bit for bit, and the same totals.
TEST_P(C3dGolden, TheSameRecordingAsATableAndAsAC3dGivesTheSameCorrections)
{
  const GoldenCase& c = GetParam();
  jitter::JointTable table = jitter::ReadJointTableFile(c.Input);
  const double rate = OneFrameRate(table);
  ASSERT_GT(rate, 0.0);
  jitter_testing::C3dRecipe recipe;
  recipe.Labels = table.JointNames;
  recipe.Units = "m";
  recipe.Rate = std::round(rate);
  recipe.Frames = table.Poses();
  recipe.Sample = [&table](std::size_t f, std::size_t j)
  {
    const double* xyz = &table.Positions[(f * table.Joints() + j) * 3];
    return jitter_testing::C3dSample{ xyz[0], xyz[1], xyz[2], 1.0 };
  };
  jitter::JointTable same = table;
  for (std::size_t p = 0; p < same.Poses(); ++p)
  {
    same.Times[p] = static_cast<double>(p) / recipe.Rate; // as the C3D reader gives them
  }
  for (double& v : same.Positions)
  {
    v = jitter_testing::StoredCoordinate(recipe, v);
  }
  jitter_testing::TemporaryFolder folder;
  const std::string c3d = folder.File("case.c3d");
  const std::string tsv = folder.File("case.tsv");
  jitter_testing::WriteFileBytes(c3d, jitter_testing::MakeC3d(recipe));
  jitter::WriteJointTableFile(tsv, same);

  const Corrected fromTable = Correct(tsv, c, table.Poses());
  const Corrected fromC3d = Correct(c3d, c, table.Poses());
  EXPECT_TRUE(SameBits(fromTable.Positions, fromC3d.Positions));
  EXPECT_EQ(fromTable.Jumps, fromC3d.Jumps);
  EXPECT_EQ(fromTable.Twitches, fromC3d.Twitches);
  EXPECT_EQ(fromTable.Points, fromC3d.Points);
  // The 32-bit values are near enough to the reference's for its totals to hold.
  EXPECT_EQ(fromC3d.Jumps, static_cast<vtkIdType>(c.Jumps));
  EXPECT_EQ(fromC3d.Twitches, static_cast<vtkIdType>(c.Twitches));
}

std::string CaseName(const ::testing::TestParamInfo<GoldenCase>& info)
{
  return jitter_testing::TestName(info.param);
}

INSTANTIATE_TEST_SUITE_P(OneFrameRate, C3dGolden, ::testing::ValuesIn(OneRateCases()), CaseName);

// The cases of the steady 30 Hz recording: half of them, every method among them.
TEST(C3dPipeline, HalfTheGoldenCasesGoThroughC3d)
{
  const std::vector<GoldenCase> all = jitter_testing::LoadGoldenCases();
  const std::vector<GoldenCase> steady = OneRateCases();
  EXPECT_EQ(2 * steady.size(), all.size());
  std::set<std::string> methods;
  for (const GoldenCase& c : all)
  {
    methods.insert(c.Method);
  }
  for (const GoldenCase& c : steady)
  {
    methods.erase(c.Method);
  }
  EXPECT_TRUE(methods.empty());
}

std::vector<double> WriteAndCollect(
  vtkJointSequenceReader* reader, vtkJitterCorrectionFilter* filter, const std::string& output)
{
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(output.c_str());
  vtkNew<jitter_testing::MessageObserver> messages;
  writer->AddObserver(vtkCommand::ErrorEvent, messages);
  EXPECT_EQ(writer->Write(), 1);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  std::vector<double> positions;
  reader->UpdateInformation();
  for (const double t : vtkJointArrays::TimeSteps(reader->GetOutputInformation(0)))
  {
    filter->UpdateTimeStep(t);
    vtkPolyData* out = filter->GetOutput();
    for (vtkIdType j = 0; j < out->GetNumberOfPoints(); ++j)
    {
      double xyz[3];
      out->GetPoint(j, xyz);
      positions.insert(positions.end(), xyz, xyz + 3);
    }
  }
  return positions;
}

// The project's sample as a C3D (16-bit integers in steps of 0.1 mm, analog channels):
// corrected with a threshold nothing reaches, it is written back byte for byte; corrected,
// only the corrected samples differ, each the nearest step to the filter's value.
TEST(C3dPipeline, ACorrectedC3dIsItsSourceWithTheCorrectedSamplesReplaced)
{
  const std::string input = SampleFile("sample_recording.c3d");
  jitter_testing::TemporaryFolder folder;
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());

  filter->SetVelocityThreshold(1000.0);
  const std::string same = folder.File("same.c3d");
  WriteAndCollect(reader, filter, same);
  EXPECT_EQ(jitter_testing::ReadFileBytes(same), jitter_testing::ReadFileBytes(input));

  filter->SetVelocityThreshold(1.0);
  const std::string corrected = folder.File("corrected.c3d");
  const std::vector<double> values = WriteAndCollect(reader, filter, corrected);
  ASSERT_GT(filter->GetNumberOfCorrections(), 0);
  const jitter::JointTable before = jitter::ReadJointTableFile(input);
  const jitter::JointTable after = jitter::ReadJointTableFile(corrected);
  ASSERT_EQ(values.size(), before.Positions.size());
  ASSERT_EQ(after.Positions.size(), before.Positions.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    const bool same_value = std::memcmp(&values[i], &before.Positions[i], sizeof(double)) == 0 ||
                            (std::isnan(values[i]) && std::isnan(before.Positions[i]));
    if (same_value)
    {
      EXPECT_EQ(std::memcmp(&after.Positions[i], &before.Positions[i], sizeof(double)), 0) << i;
      continue;
    }
    ++changed;
    const double step = static_cast<double>(0.1f);
    EXPECT_EQ(after.Positions[i], std::round(values[i] / step) * step) << i;
  }
  EXPECT_GT(changed, 0u);
  // The analog samples, parameters and header: everything but the point words.
  const std::string a = jitter_testing::ReadFileBytes(input);
  const std::string b = jitter_testing::ReadFileBytes(corrected);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.substr(0, 1024), b.substr(0, 1024));
  const std::size_t frameBytes = (4 * 6 + 2 * 4) * 2;
  for (std::size_t f = 0; f < 300; ++f)
  {
    const std::size_t analog = 1024 + f * frameBytes + 6 * 8;
    EXPECT_EQ(a.substr(analog, 16), b.substr(analog, 16)) << "frame " << f;
  }
}

TEST(C3dPipeline, TheReaderSaysWhereTheC3dCameFrom)
{
  vtkNew<vtkJointSequenceReader> reader;
  const std::string input = SampleFile("sample_recording.c3d");
  reader->SetFileName(input.c_str());
  reader->UpdateTimeStep(0.0);
  vtkPolyData* output = reader->GetOutput();
  EXPECT_EQ(vtkJointArrays::FieldText(output, vtkJointArrays::SourceFile), input);
  EXPECT_EQ(vtkJointArrays::LengthUnitOf(output), "mm");
  EXPECT_EQ(output->GetNumberOfPoints(), 6);
}

} // namespace
