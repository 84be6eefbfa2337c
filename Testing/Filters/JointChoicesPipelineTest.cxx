// SPDX-License-Identifier: BSD-3-Clause
// The filter's joint selection and per-joint parameters: composed golden cases through the
// reader and the filter, the artifact table's values per row, joints left out, and the
// errors for names and values the filter cannot take.
#include "FormatRegistry.h"
#include "GoldenCases.h"
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointArrays.h"
#include "vtkJointSequenceReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{

using jitter_testing::GoldenCase;

// The default-method cases in poses of the steady recording: several thresholds and
// windows of one input.
std::vector<GoldenCase> SteadyCases()
{
  std::vector<GoldenCase> cases;
  for (const GoldenCase& c : jitter_testing::LoadGoldenCases("default"))
  {
    if (c.WindowUnit == "poses" && c.Input.find("steady") != std::string::npos)
    {
      cases.push_back(c);
    }
  }
  return cases;
}

TEST(JointChoicesPipeline, EachJointCorrectedWithItsOwnParametersIsItsReferenceCase)
{
  const std::vector<GoldenCase> cases = SteadyCases();
  ASSERT_GE(cases.size(), 3u);
  const jitter::JointTable input = jitter::ReadJointTableFile(cases[0].Input);
  std::vector<jitter::JointTable> expected;
  for (const GoldenCase& c : cases)
  {
    expected.push_back(jitter::ReadJointTableFile(c.Expected));
  }
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(cases[0].Input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetVelocityThreshold(9.0); // no joint keeps the filter's own
  filter->SetWindow(7);
  for (std::size_t j = 0; j < input.Joints(); ++j)
  {
    const GoldenCase& c = cases[j % cases.size()];
    // In another letter case: matched all the same.
    std::string name = input.JointNames[j];
    if (j == 1)
    {
      for (char& ch : name)
      {
        ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      }
    }
    filter->AddJointParameters(name.c_str(), std::to_string(c.VelocityThreshold).c_str(),
      std::to_string(static_cast<int>(c.Window)).c_str());
  }
  vtkNew<jitter_testing::MessageObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  std::size_t mismatches = 0;
  for (std::size_t p = 0; p < input.Poses(); ++p)
  {
    ASSERT_TRUE(filter->UpdateTimeStep(input.Times[p])) << messages->AllErrors();
    vtkPolyData* output = filter->GetOutput();
    ASSERT_EQ(output->GetNumberOfPoints(), static_cast<vtkIdType>(input.Joints()))
      << messages->AllErrors();
    for (std::size_t j = 0; j < input.Joints(); ++j)
    {
      const jitter::JointTable& want = expected[j % cases.size()];
      double xyz[3];
      output->GetPoint(static_cast<vtkIdType>(j), xyz);
      for (int a = 0; a < 3; ++a)
      {
        if (!(std::fabs(xyz[a] - want.Positions[(p * input.Joints() + j) * 3 + a]) <= 1e-9))
        {
          ++mismatches;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(filter->GetNumberOfJoints(), static_cast<int>(input.Joints()));
  EXPECT_EQ(std::string(filter->GetJointName(2)), input.JointNames[2]);

  // Each row of the artifact table says what its joint was corrected with.
  vtkTable* events = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  auto* joint = vtkIdTypeArray::SafeDownCast(events->GetColumnByName("Joint"));
  auto* threshold = vtkDoubleArray::SafeDownCast(events->GetColumnByName("VelocityThreshold"));
  auto* window = vtkDoubleArray::SafeDownCast(events->GetColumnByName("Window"));
  ASSERT_TRUE(joint && threshold && window);
  ASSERT_GT(events->GetNumberOfRows(), 0);
  for (vtkIdType r = 0; r < events->GetNumberOfRows(); ++r)
  {
    const GoldenCase& c = cases[static_cast<std::size_t>(joint->GetValue(r)) % cases.size()];
    EXPECT_EQ(threshold->GetValue(r), c.VelocityThreshold) << r;
    EXPECT_EQ(window->GetValue(r), c.Window) << r;
  }
  // Every joint corrected: all of them listed.
  auto* corrected = vtkStringArray::SafeDownCast(
    filter->GetOutput()->GetFieldData()->GetAbstractArray("CorrectedJoints"));
  ASSERT_NE(corrected, nullptr);
  EXPECT_EQ(corrected->GetNumberOfValues(), static_cast<vtkIdType>(input.Joints()));
}

TEST(JointChoicesPipeline, AJointSwitchedOffPassesThroughUnlabelled)
{
  const GoldenCase c = SteadyCases().front();
  const jitter::JointTable input = jitter::ReadJointTableFile(c.Input);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(c.Input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetVelocityThreshold(c.VelocityThreshold);
  filter->SetWindow(c.Window);
  filter->UpdateTimeStep(input.Times[0]);
  auto total = [&filter]
  {
    return vtkIdTypeArray::SafeDownCast(
      filter->GetOutput()->GetFieldData()->GetArray("NumberOfCorrectedPoints"))
      ->GetValue(0);
  };
  const vtkIdType all = total();
  ASSERT_EQ(all, static_cast<vtkIdType>(c.CorrectedPoints));
  EXPECT_EQ(filter->GetOutput()->GetFieldData()->GetAbstractArray("CorrectedJoints"), nullptr);

  const std::string off = input.JointNames[0];
  filter->SetJointStatus(off.c_str(), 0);
  EXPECT_EQ(filter->GetJointStatus(off.c_str()), 0);
  EXPECT_EQ(filter->GetJointStatus(input.JointNames[1].c_str()), 1);
  for (std::size_t p = 0; p < input.Poses(); ++p)
  {
    filter->UpdateTimeStep(input.Times[p]);
    vtkPolyData* output = filter->GetOutput();
    double xyz[3];
    output->GetPoint(0, xyz);
    for (int a = 0; a < 3; ++a)
    {
      ASSERT_EQ(xyz[a], input.Positions[p * input.Joints() * 3 + a]) << p;
    }
    auto* labels =
      vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetArray("ArtifactType"));
    ASSERT_NE(labels, nullptr);
    ASSERT_EQ(labels->GetValue(0), 0) << p;
  }
  vtkTable* events = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  auto* joint = vtkIdTypeArray::SafeDownCast(events->GetColumnByName("Joint"));
  for (vtkIdType r = 0; r < events->GetNumberOfRows(); ++r)
  {
    EXPECT_NE(joint->GetValue(r), 0) << r;
  }
  EXPECT_LT(total(), all); // the head had artifacts: the totals are the other joints'
  auto* corrected = vtkStringArray::SafeDownCast(
    filter->GetOutput()->GetFieldData()->GetAbstractArray("CorrectedJoints"));
  ASSERT_NE(corrected, nullptr);
  EXPECT_EQ(corrected->GetNumberOfValues(), static_cast<vtkIdType>(input.Joints() - 1));
  EXPECT_EQ(corrected->GetValue(0), input.JointNames[1]);

  filter->EnableAllJoints();
  filter->UpdateTimeStep(input.Times[0]);
  EXPECT_EQ(total(), all);
}

TEST(JointChoicesPipeline, UnknownNamesAndBadValuesAreErrorsNamingThem)
{
  const GoldenCase c = SteadyCases().front();
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(c.Input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<jitter_testing::MessageObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);

  filter->AddJointParameters("Tail", "2", "");
  filter->SetJointStatus("Wing", 0);
  filter->UpdateTimeStep(0.0);
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(messages->Errors[0].find("Joint selection or parameters: no joints named 'Wing', "
                                     "'Tail' in the input (its joints: Head, Neck, HandLeft, "
                                     "HandRight, FootLeft)"),
    std::string::npos)
    << messages->Errors[0];
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  filter->EnableAllJoints();
  filter->ClearJointParameters();
  filter->AddJointParameters("HandLeft", "fast", "");
  messages->Errors.clear();
  filter->UpdateTimeStep(0.0);
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(
    messages->Errors[0].find("joint 'HandLeft': the velocity threshold 'fast' is not a number"),
    std::string::npos)
    << messages->Errors[0];

  filter->ClearJointParameters();
  filter->AddJointParameters("HandLeft", "", "2.5"); // not a whole number of poses
  messages->Errors.clear();
  filter->UpdateTimeStep(0.0);
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(messages->Errors[0].find("joint 'HandLeft': Window"), std::string::npos)
    << messages->Errors[0];

  filter->ClearJointParameters();
  messages->Errors.clear();
  filter->UpdateTimeStep(0.0);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 5);
}

} // namespace

namespace
{

// The reader names its joints in its pipeline information: the filter lists them (for
// ParaView's selection list) before any data flows.
TEST(JointChoicesPipeline, TheFilterListsTheJointsBeforeAnyData)
{
  const GoldenCase c = SteadyCases().front();
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(c.Input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->UpdateInformation();
  ASSERT_EQ(filter->GetNumberOfJointArrays(), 5);
  EXPECT_STREQ(filter->GetJointArrayName(0), "Head");
  EXPECT_STREQ(filter->GetJointArrayName(4), "FootLeft");
  EXPECT_EQ(filter->GetJointArrayName(5), nullptr);
  EXPECT_EQ(filter->GetJointArrayStatus("Neck"), 1);
  filter->SetJointArrayStatus("Neck", 0);
  EXPECT_EQ(filter->GetJointArrayStatus("Neck"), 0);
}

} // namespace
