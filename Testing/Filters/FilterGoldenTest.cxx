// SPDX-License-Identifier: BSD-3-Clause
// Reader -> filter through the VTK pipeline against the golden cases: every time step of
// the output within 1e-9 m of the expected table, and the field-data totals equal.
#include "GoldenCases.h"
#include "JointTableParser.h"
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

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
  filter->SetVelocityThreshold(c.VelocityThreshold);
  filter->SetWindow(c.Window);
  filter->SetWindowUnit(c.WindowUnit == "poses" ? vtkJitterCorrectionFilter::POSES
                        : c.WindowUnit == "s"   ? vtkJitterCorrectionFilter::SECONDS
                                                : vtkJitterCorrectionFilter::MILLISECONDS);
  const char* const methods[] = { "default", "linear", "cubic", "pchip", "akima" };
  for (int m = 0; m < 5; ++m)
  {
    if (c.Method == methods[m])
    {
      filter->SetInterpolationMethod(m);
    }
  }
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
}

std::string CaseName(const ::testing::TestParamInfo<GoldenCase>& info)
{
  return info.param.Name;
}

INSTANTIATE_TEST_SUITE_P(
  AllMethods, FilterGoldenTest, ::testing::ValuesIn(jitter_testing::LoadGoldenCases()), CaseName);

} // namespace
