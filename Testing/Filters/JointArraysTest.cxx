// SPDX-License-Identifier: BSD-3-Clause
// The look-ups the filter and the writer share.
#include "vtkJointArrays.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

namespace
{

TEST(JointArrays, TimeSteps)
{
  vtkNew<vtkInformation> info;
  EXPECT_TRUE(vtkJointArrays::TimeSteps(info).empty());
  EXPECT_TRUE(vtkJointArrays::TimeSteps(nullptr).empty());
  const double times[] = { 0.0, 0.25, 1.5 };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times, 3);
  EXPECT_EQ(vtkJointArrays::TimeSteps(info), (std::vector<double>{ 0.0, 0.25, 1.5 }));
}

TEST(JointArrays, NamesAndUnit)
{
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(3);
  data->SetPoints(points);
  EXPECT_EQ(vtkJointArrays::JointNames(data), (std::vector<std::string>{ "", "", "" }));
  EXPECT_EQ(vtkJointArrays::LengthUnitOf(data), "");

  vtkNew<vtkStringArray> names;
  names->SetName("JointName");
  names->InsertNextValue("Head");
  names->InsertNextValue("");            // a point the array leaves unnamed
  data->GetPointData()->AddArray(names); // and one it does not reach
  std::vector<std::string> got = vtkJointArrays::JointNames(data);
  EXPECT_EQ(got, (std::vector<std::string>{ "Head", "", "" }));
  vtkJointArrays::NameUnnamedJoints(got, 7);
  EXPECT_EQ(got, (std::vector<std::string>{ "Head", "Joint8", "Joint9" }));

  vtkNew<vtkStringArray> unit;
  unit->SetName("LengthUnit");
  unit->InsertNextValue("mm");
  data->GetFieldData()->AddArray(unit);
  EXPECT_EQ(vtkJointArrays::LengthUnitOf(data), "mm");
  EXPECT_EQ(vtkJointArrays::JointNames(nullptr).size(), 0u);
}

} // namespace
