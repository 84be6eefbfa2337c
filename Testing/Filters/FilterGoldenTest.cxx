// SPDX-License-Identifier: BSD-3-Clause
// Reader -> filter through the VTK pipeline against the golden cases: every time step of
// the output within 1e-9 m of the expected table, and the field-data totals equal.
#include "FormatRegistry.h"
#include "GoldenCases.h"
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using jitter_testing::GoldenCase;

class FilterGoldenTest : public ::testing::TestWithParam<GoldenCase>
{
};

TEST_P(FilterGoldenTest, EveryTimeStepMatchesTheReference)
{
  const GoldenCase& c = GetParam();
  const jitter::JointTable expected = jitter::ReadJointTableFile(c.Expected);

  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(c.Input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  ASSERT_TRUE(jitter_testing::ConfigureForCase(filter, c)) << "unknown method " << c.Method;
  vtkNew<jitter_testing::MessageObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);

  std::size_t mismatches = 0;
  for (std::size_t p = 0; p < expected.Poses(); ++p)
  {
    ASSERT_TRUE(filter->UpdateTimeStep(expected.Times[p])) << messages->AllErrors();
    vtkPolyData* output = filter->GetOutput();
    ASSERT_EQ(output->GetNumberOfPoints(), static_cast<vtkIdType>(c.Joints))
      << messages->AllErrors();
    for (vtkIdType j = 0; j < output->GetNumberOfPoints(); ++j)
    {
      double xyz[3];
      output->GetPoint(j, xyz);
      for (int a = 0; a < 3; ++a)
      {
        const double want =
          expected.Positions[(p * c.Joints + static_cast<std::size_t>(j)) * 3 + a];
        if (!(std::fabs(xyz[a] - want) <= 1e-9) && mismatches++ < 5)
        {
          ADD_FAILURE() << "pose " << p << " joint " << j << " axis " << a << ": got " << xyz[a]
                        << ", expected " << want;
        }
      }
    }
    if (p == 0 || p + 1 == expected.Poses())
    {
      vtkFieldData* fd = output->GetFieldData();
      EXPECT_EQ(vtkIdTypeArray::SafeDownCast(fd->GetArray("NumberOfJumps"))->GetValue(0),
        static_cast<vtkIdType>(c.Jumps));
      EXPECT_EQ(vtkIdTypeArray::SafeDownCast(fd->GetArray("NumberOfTwitches"))->GetValue(0),
        static_cast<vtkIdType>(c.Twitches));
      EXPECT_EQ(vtkIdTypeArray::SafeDownCast(fd->GetArray("NumberOfCorrectedPoints"))->GetValue(0),
        static_cast<vtkIdType>(c.CorrectedPoints));
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(filter->GetNumberOfCorrections(), 1);

  // The artifact table agrees with the totals: one row per twitch and per jump, and their
  // poses are the corrected points.
  vtkTable* events = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  ASSERT_NE(events, nullptr);
  auto* type = vtkStringArray::SafeDownCast(events->GetColumnByName("Type"));
  auto* first = vtkIdTypeArray::SafeDownCast(events->GetColumnByName("FirstPose"));
  auto* last = vtkIdTypeArray::SafeDownCast(events->GetColumnByName("LastPose"));
  auto* start = vtkDoubleArray::SafeDownCast(events->GetColumnByName("StartTime"));
  auto* peak = vtkDoubleArray::SafeDownCast(events->GetColumnByName("PeakSpeed"));
  ASSERT_TRUE(type && first && last && start && peak);
  std::size_t twitches = 0, jumps = 0, corrected = 0;
  for (vtkIdType r = 0; r < events->GetNumberOfRows(); ++r)
  {
    const std::string kind = type->GetValue(r);
    const auto size = static_cast<std::size_t>(last->GetValue(r) - first->GetValue(r) + 1);
    twitches += kind == "twitch";
    jumps += kind == "jump";
    corrected += (kind == "twitch" || kind == "jump") ? size : 0;
    EXPECT_TRUE(kind == "twitch" || kind == "jump" || kind == "held") << kind;
    EXPECT_EQ(start->GetValue(r), expected.Times[static_cast<std::size_t>(first->GetValue(r))]);
    EXPECT_GT(peak->GetValue(r), c.VelocityThreshold); // every event starts above it
    if (r > 0)
    {
      EXPECT_LE(first->GetValue(r - 1), first->GetValue(r)); // in pose order
    }
  }
  EXPECT_EQ(twitches, c.Twitches);
  EXPECT_EQ(jumps, c.Jumps);
  EXPECT_EQ(corrected, c.CorrectedPoints);
}

std::string CaseName(const ::testing::TestParamInfo<GoldenCase>& info)
{
  return jitter_testing::TestName(info.param);
}

INSTANTIATE_TEST_SUITE_P(
  AllMethods, FilterGoldenTest, ::testing::ValuesIn(jitter_testing::GoldenCasesOrNone()), CaseName);

} // namespace
