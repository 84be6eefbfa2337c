// SPDX-License-Identifier: BSD-3-Clause
// vtkJitterCorrectionFilter in a real pipeline: how often upstream executes, what a
// property or upstream change does, what the output holds, and how bad input is reported.
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVariant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{

using jitter_testing::CountingJointSource;
using jitter_testing::MessageObserver;

constexpr std::size_t Poses = 20;
constexpr std::size_t Joints = 3;

// 10 Hz, three joints at x = 0, 1, 2 drifting by 1 mm per pose along x; joint 1 twitches
// 1 m up (10 m/s) at pose 5 and is back at pose 6: one twitch, one corrected point.
vtkSmartPointer<CountingJointSource> MakeSource(std::size_t poses = Poses)
{
  auto source = vtkSmartPointer<CountingJointSource>::New();
  source->Joints = Joints;
  for (std::size_t p = 0; p < poses; ++p)
  {
    source->Times.push_back(0.1 * static_cast<double>(p));
    for (std::size_t j = 0; j < Joints; ++j)
    {
      const double y = (j == 1 && p == 5) ? 1.0 : 0.0;
      source->Positions.insert(source->Positions.end(),
        { static_cast<double>(j) + 0.001 * static_cast<double>(p), y, 0.0 });
    }
  }
  return source;
}

struct Pipeline
{
  vtkSmartPointer<CountingJointSource> Source = MakeSource();
  vtkNew<vtkJitterCorrectionFilter> Filter;
  vtkNew<MessageObserver> Messages;

  Pipeline()
  {
    this->Filter->SetInputConnection(this->Source->GetOutputPort());
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Messages);
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Messages);
  }

  vtkPolyData* At(std::size_t step)
  {
    this->Filter->UpdateTimeStep(this->Source->Times[step]);
    return this->Filter->GetOutput();
  }
};

vtkIdType Count(vtkPolyData* data, const char* name)
{
  auto* array = vtkIdTypeArray::SafeDownCast(data->GetFieldData()->GetArray(name));
  return array ? array->GetValue(0) : -1;
}

TEST(FilterPipeline, FirstUpdatePullsEveryTimeStepOnceAndLaterRequestsNone)
{
  Pipeline pipeline;
  vtkPolyData* output = pipeline.At(7);
  EXPECT_EQ(pipeline.Source->Executions, static_cast<int>(Poses));
  EXPECT_EQ(pipeline.Filter->GetNumberOfCorrections(), 1);
  ASSERT_EQ(output->GetNumberOfPoints(), static_cast<vtkIdType>(Joints));

  // Every other time step, in any order, is served from the kept result.
  for (const std::size_t step : { 5u, 0u, 19u, 6u, 5u, 12u })
  {
    output = pipeline.At(step);
    double xyz[3];
    output->GetPoint(1, xyz);
    EXPECT_NEAR(xyz[0], 1.0 + 0.001 * static_cast<double>(step), 1e-12) << "step " << step;
    EXPECT_NEAR(xyz[1], 0.0, 1e-12) << "step " << step; // the twitch at step 5 is gone
    auto* labels =
      vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetArray("ArtifactType"));
    ASSERT_NE(labels, nullptr);
    EXPECT_EQ(labels->GetValue(1), step == 5 ? 1 : 0) << "step " << step;
    EXPECT_DOUBLE_EQ(
      output->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), pipeline.Source->Times[step]);
  }
  EXPECT_EQ(pipeline.Source->Executions, static_cast<int>(Poses));
  EXPECT_EQ(pipeline.Filter->GetNumberOfCorrections(), 1);
  EXPECT_TRUE(pipeline.Messages->Errors.empty()) << pipeline.Messages->AllErrors();
}

TEST(FilterPipeline, TimeBetweenStepsShowsTheStepThatStartedBefore)
{
  Pipeline pipeline;
  pipeline.Filter->UpdateTimeStep(0.53); // between step 5 (0.5) and step 6 (0.6)
  auto* labels = pipeline.Filter->GetOutput()->GetPointData()->GetArray("ArtifactType");
  EXPECT_EQ(labels->GetTuple1(1), 1.0);
  pipeline.Filter->UpdateTimeStep(-5.0); // before the first: the first
  double xyz[3];
  pipeline.Filter->GetOutput()->GetPoint(2, xyz);
  EXPECT_DOUBLE_EQ(xyz[0], 2.0);
}

TEST(FilterPipeline, PropertyChangeRecomputesFromTheKeptInput)
{
  Pipeline pipeline;
  EXPECT_EQ(Count(pipeline.At(5), "NumberOfTwitches"), 1);
  pipeline.Filter->SetVelocityThreshold(20.0); // the 10 m/s twitch is now below threshold
  vtkPolyData* output = pipeline.At(5);
  EXPECT_EQ(Count(output, "NumberOfTwitches"), 0);
  double xyz[3];
  output->GetPoint(1, xyz);
  EXPECT_DOUBLE_EQ(xyz[1], 1.0);
  EXPECT_EQ(pipeline.Filter->GetNumberOfCorrections(), 2);
  EXPECT_EQ(pipeline.Source->Executions, static_cast<int>(Poses)); // not pulled again
  // Setting the same value again is not a change.
  pipeline.Filter->SetVelocityThreshold(20.0);
  pipeline.At(3);
  EXPECT_EQ(pipeline.Filter->GetNumberOfCorrections(), 2);
}

TEST(FilterPipeline, UpstreamChangePullsTheInputAgain)
{
  Pipeline pipeline;
  pipeline.At(0);
  pipeline.Source->Positions[(5 * Joints + 1) * 3 + 1] = 0.0; // remove the twitch
  pipeline.Source->Modified();
  vtkPolyData* output = pipeline.At(5);
  EXPECT_EQ(pipeline.Source->Executions, 2 * static_cast<int>(Poses));
  EXPECT_EQ(Count(output, "NumberOfTwitches"), 0);
  EXPECT_EQ(pipeline.Filter->GetNumberOfCorrections(), 2);
}

TEST(FilterPipeline, NewInputConnectionPullsTheNewInput)
{
  Pipeline pipeline;
  pipeline.At(0);
  auto other = MakeSource(10);
  pipeline.Filter->SetInputConnection(other->GetOutputPort());
  pipeline.Filter->UpdateTimeStep(0.2);
  EXPECT_EQ(other->Executions, 10);
  EXPECT_EQ(pipeline.Filter->GetOutput()->GetNumberOfPoints(), static_cast<vtkIdType>(Joints));
}

TEST(FilterPipeline, OutputKeepsTheStructureAndAddsTheResultArrays)
{
  Pipeline pipeline;
  vtkPolyData* output = pipeline.At(1);
  EXPECT_EQ(output->GetNumberOfVerts(), static_cast<vtkIdType>(Joints));
  auto* names = vtkStringArray::SafeDownCast(output->GetPointData()->GetAbstractArray("JointName"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(2), "Joint2");
  EXPECT_NE(
    vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetArray("ArtifactType")), nullptr);
  ASSERT_NE(output->GetPointData()->GetScalars(), nullptr);
  EXPECT_STREQ(output->GetPointData()->GetScalars()->GetName(), "ArtifactType");
  auto* speed = vtkDoubleArray::SafeDownCast(output->GetPointData()->GetArray("Speed"));
  ASSERT_NE(speed, nullptr);
  EXPECT_NEAR(speed->GetValue(0), 0.01, 1e-12); // 1 mm in 0.1 s
  EXPECT_DOUBLE_EQ(pipeline.At(0)->GetPointData()->GetArray("Speed")->GetTuple1(0), 0.0);
  EXPECT_EQ(Count(output, "NumberOfTwitches"), 1);
  EXPECT_EQ(Count(output, "NumberOfJumps"), 0);
  EXPECT_EQ(Count(output, "NumberOfCorrectedPoints"), 1);
  EXPECT_EQ(output->GetPoints()->GetDataType(), VTK_DOUBLE);
}

TEST(FilterPipeline, PointArraysThatChangeWithTimeAreKeptPerStep)
{
  Pipeline pipeline;
  pipeline.Source->VaryingPointArray = true;
  pipeline.Source->Modified();
  for (const std::size_t step : { 7u, 0u, 19u })
  {
    auto* values = pipeline.At(step)->GetPointData()->GetArray("StepValue");
    ASSERT_NE(values, nullptr);
    EXPECT_EQ(values->GetTuple1(2), static_cast<double>(step * 100 + 2));
  }
}

TEST(FilterPipeline, FloatPointsAreAccepted)
{
  Pipeline pipeline;
  pipeline.Source->FloatPoints = true;
  EXPECT_EQ(Count(pipeline.At(5), "NumberOfTwitches"), 1);
  // Every corrected pose must be the one a source of doubles gives from the same values.
  Pipeline doubles;
  for (double& value : doubles.Source->Positions)
  {
    value = static_cast<float>(value);
  }
  for (std::size_t step = 0; step < pipeline.Source->Times.size(); ++step)
  {
    vtkPolyData* fromFloats = pipeline.At(step);
    vtkPolyData* fromDoubles = doubles.At(step);
    ASSERT_EQ(fromFloats->GetNumberOfPoints(), fromDoubles->GetNumberOfPoints());
    for (vtkIdType p = 0; p < fromFloats->GetNumberOfPoints(); ++p)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        EXPECT_EQ(fromFloats->GetPoint(p)[axis], fromDoubles->GetPoint(p)[axis])
          << "step " << step << ", joint " << p << ", axis " << axis;
      }
    }
  }
}

TEST(FilterPipeline, LengthUnitAutoFollowsTheInputFieldData)
{
  Pipeline pipeline;
  pipeline.Source->LengthUnit = "cm"; // the 1-unit twitch is 1 cm: 0.1 m/s, below 1 m/s
  EXPECT_EQ(Count(pipeline.At(5), "NumberOfTwitches"), 0);
  pipeline.Filter->SetLengthUnit(vtkJitterCorrectionFilter::METERS);
  EXPECT_EQ(Count(pipeline.At(5), "NumberOfTwitches"), 1);
  pipeline.Filter->SetLengthUnit(vtkJitterCorrectionFilter::MILLIMETERS);
  EXPECT_EQ(Count(pipeline.At(5), "NumberOfTwitches"), 0);
  pipeline.Filter->SetLengthUnit(vtkJitterCorrectionFilter::AUTO);
  pipeline.Source->LengthUnit = "furlong";
  pipeline.Source->Modified();
  EXPECT_EQ(pipeline.At(5)->GetNumberOfPoints(), 0);
  ASSERT_FALSE(pipeline.Messages->Errors.empty());
  EXPECT_NE(pipeline.Messages->Errors.back().find("'furlong'"), std::string::npos);
}

TEST(FilterPipeline, PointCountChangeIsAnErrorNamingTheStep)
{
  Pipeline pipeline;
  pipeline.Source->DropPointAtStep = 4;
  vtkPolyData* output = pipeline.At(0);
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
  ASSERT_EQ(pipeline.Messages->Errors.size(), 1u);
  EXPECT_NE(
    pipeline.Messages->Errors[0].find("the number of points changes from 3 at time step 0 (t = 0 "
                                      "s) to 2 at time step 4 (t = 0.40000000000000002 s)"),
    std::string::npos)
    << pipeline.Messages->Errors[0];
  // Later requests report it again and do not pull the bad input over and over.
  const int executions = pipeline.Source->Executions;
  EXPECT_EQ(pipeline.At(3)->GetNumberOfPoints(), 0);
  EXPECT_EQ(pipeline.Source->Executions, executions);
  EXPECT_EQ(pipeline.Messages->Errors.size(), 2u);
  // Once upstream is fixed, it works again.
  pipeline.Source->DropPointAtStep = static_cast<std::size_t>(-1);
  pipeline.Source->Modified();
  EXPECT_EQ(pipeline.At(3)->GetNumberOfPoints(), static_cast<vtkIdType>(Joints));
}

TEST(FilterPipeline, NonIncreasingTimeStepsAreAnError)
{
  Pipeline pipeline;
  pipeline.Source->Times[3] = pipeline.Source->Times[2];
  pipeline.Filter->UpdateTimeStep(0.0);
  EXPECT_EQ(pipeline.Filter->GetOutput()->GetNumberOfPoints(), 0);
  ASSERT_EQ(pipeline.Messages->Errors.size(), 1u);
  EXPECT_NE(pipeline.Messages->Errors[0].find("timestamps must increase strictly, but pose 3"),
    std::string::npos)
    << pipeline.Messages->Errors[0];
  EXPECT_EQ(pipeline.Source->Executions, 1); // upstream was not pulled through
}

TEST(FilterPipeline, InvalidPropertiesAreErrorsAndTheOutputIsEmpty)
{
  struct Case
  {
    const char* Expected;
    void (*Set)(vtkJitterCorrectionFilter*);
  };
  const Case cases[] = {
    { "VelocityThreshold", [](vtkJitterCorrectionFilter* f) { f->SetVelocityThreshold(0.0); } },
    { "VelocityThreshold", [](vtkJitterCorrectionFilter* f) { f->SetVelocityThreshold(-2.0); } },
    { "VelocityThreshold", [](vtkJitterCorrectionFilter* f)
      { f->SetVelocityThreshold(std::numeric_limits<double>::quiet_NaN()); } },
    { "VelocityThreshold", [](vtkJitterCorrectionFilter* f)
      { f->SetVelocityThreshold(std::numeric_limits<double>::infinity()); } },
    { "Window", [](vtkJitterCorrectionFilter* f) { f->SetWindow(-1.0); } },
    { "Window", [](vtkJitterCorrectionFilter* f)
      { f->SetWindow(std::numeric_limits<double>::quiet_NaN()); } },
    { "Window in poses must be a whole number",
      [](vtkJitterCorrectionFilter* f) { f->SetWindow(2.5); } },
    { "WindowUnit", [](vtkJitterCorrectionFilter* f) { f->SetWindowUnit(7); } },
    { "InterpolationMethod", [](vtkJitterCorrectionFilter* f) { f->SetInterpolationMethod(12); } },
    { "LengthUnit", [](vtkJitterCorrectionFilter* f) { f->SetLengthUnit(-1); } },
  };
  for (const Case& c : cases)
  {
    Pipeline pipeline;
    c.Set(pipeline.Filter);
    EXPECT_EQ(pipeline.At(2)->GetNumberOfPoints(), 0) << c.Expected;
    ASSERT_EQ(pipeline.Messages->Errors.size(), 1u) << c.Expected;
    EXPECT_NE(pipeline.Messages->Errors[0].find(c.Expected), std::string::npos)
      << pipeline.Messages->Errors[0];
  }
  // A fraction of a second is a fine window, and fixing the property recovers.
  Pipeline pipeline;
  pipeline.Filter->SetWindow(2.5);
  pipeline.At(2);
  pipeline.Filter->SetWindowUnitToSeconds();
  EXPECT_EQ(pipeline.At(2)->GetNumberOfPoints(), static_cast<vtkIdType>(Joints));
}

TEST(FilterPipeline, SingleStepInputPassesThroughWithAWarning)
{
  for (const std::size_t poses : { 1u, 0u })
  {
    Pipeline pipeline;
    pipeline.Source = MakeSource(1);
    if (poses == 0)
    {
      pipeline.Source->Times.clear(); // not temporal at all
    }
    pipeline.Filter->SetInputConnection(pipeline.Source->GetOutputPort());
    pipeline.Filter->Update();
    vtkPolyData* output = pipeline.Filter->GetOutput();
    EXPECT_EQ(output->GetNumberOfPoints(), static_cast<vtkIdType>(Joints));
    EXPECT_EQ(output->GetPointData()->GetArray("ArtifactType"), nullptr);
    EXPECT_TRUE(pipeline.Messages->Errors.empty());
    ASSERT_EQ(pipeline.Messages->Warnings.size(), 1u);
    EXPECT_NE(pipeline.Messages->Warnings[0].find("single time step"), std::string::npos);
  }
}

TEST(FilterPipeline, MissingSamplesAreMarkedAndPassThrough)
{
  Pipeline pipeline;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int a = 0; a < 3; ++a)
  {
    pipeline.Source->Positions[(10 * Joints + 2) * 3 + a] = nan;
  }
  vtkPolyData* output = pipeline.At(10);
  auto* missing = vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetArray("Missing"));
  ASSERT_NE(missing, nullptr);
  EXPECT_EQ(missing->GetValue(2), 1);
  EXPECT_EQ(missing->GetValue(1), 0);
  double xyz[3];
  output->GetPoint(2, xyz);
  EXPECT_TRUE(std::isnan(xyz[0]));
  EXPECT_TRUE(std::isnan(output->GetPointData()->GetArray("Speed")->GetTuple1(2)));
  output = pipeline.At(11);
  output->GetPoint(2, xyz);
  EXPECT_DOUBLE_EQ(xyz[0], 2.0 + 0.001 * 11); // the next pose is untouched and finite
  EXPECT_EQ(output->GetPointData()->GetArray("Speed")->GetTuple1(2), 0.0);
  EXPECT_EQ(Count(output, "NumberOfTwitches"), 1);
}

TEST(FilterPipeline, TreatZerosAsMissing)
{
  Pipeline pipeline;
  // Joint 0 sits exactly at the origin at pose 0.
  auto* missing = pipeline.At(0)->GetPointData()->GetArray("Missing");
  EXPECT_EQ(missing->GetTuple1(0), 0.0);
  pipeline.Filter->TreatZerosAsMissingOn();
  vtkPolyData* output = pipeline.At(0);
  EXPECT_EQ(output->GetPointData()->GetArray("Missing")->GetTuple1(0), 1.0);
  double xyz[3];
  output->GetPoint(0, xyz);
  EXPECT_EQ(xyz[0], 0.0); // kept as it was
  EXPECT_EQ(Count(output, "NumberOfTwitches"), 1);
  EXPECT_EQ(pipeline.Source->Executions, static_cast<int>(Poses));
}

TEST(FilterPipeline, EveryInterpolationMethodCorrectsTheTwitch)
{
  // Those that reproduce a straight line (the step kinds of interp1d do not).
  for (const int method : { vtkJitterCorrectionFilter::DEFAULT, vtkJitterCorrectionFilter::LINEAR,
         vtkJitterCorrectionFilter::CUBIC, vtkJitterCorrectionFilter::PCHIP,
         vtkJitterCorrectionFilter::AKIMA, vtkJitterCorrectionFilter::SLINEAR,
         vtkJitterCorrectionFilter::QUADRATIC })
  {
    Pipeline pipeline;
    pipeline.Filter->SetInterpolationMethod(method);
    vtkPolyData* output = pipeline.At(5);
    EXPECT_EQ(Count(output, "NumberOfTwitches"), 1) << method;
    double xyz[3];
    output->GetPoint(1, xyz);
    // The joint drifts in a straight line: every method puts it back on that line.
    EXPECT_NEAR(xyz[0], 1.005, 1e-12) << method;
    EXPECT_NEAR(xyz[1], 0.0, 1e-12) << method;
    EXPECT_TRUE(pipeline.Messages->Errors.empty()) << pipeline.Messages->AllErrors();
  }
}

TEST(FilterPipeline, SameResultWhateverTheNumberOfThreads)
{
  // 40 joints with artifacts, corrected by every method with 1, 2, 3 and 4 threads:
  // bit-identical output. 150 poses, so that the spline evaluates artifacts both in the
  // middle of its pass and at its end.
  constexpr std::size_t Steps = 150;
  auto make = []
  {
    auto source = vtkSmartPointer<CountingJointSource>::New();
    source->Joints = 40;
    for (std::size_t p = 0; p < Steps; ++p)
    {
      source->Times.push_back(0.05 * static_cast<double>(p));
      for (std::size_t j = 0; j < 40; ++j)
      {
        const double kick = ((p * 7 + j * 3) % 13 == 0) ? 0.8 : 0.0;
        const double s = 0.05 * static_cast<double>(p);
        source->Positions.insert(source->Positions.end(),
          { 0.002 * static_cast<double>(p) + kick, static_cast<double>(j) + 0.01 * s * s,
            0.01 * std::sin(s + static_cast<double>(j)) });
      }
    }
    return source;
  };
  const std::string backend = vtkSMPTools::GetBackend();
  ASSERT_TRUE(vtkSMPTools::SetBackend("STDThread"));
  for (int method = vtkJitterCorrectionFilter::DEFAULT;
       method <= vtkJitterCorrectionFilter::QUADRATIC; ++method)
  {
    std::vector<double> reference;
    std::vector<vtkIdType> referenceRows;
    vtkIdType referenceCount = -1;
    for (const int threads : { 1, 2, 3, 4 })
    {
      vtkSMPTools::Initialize(threads);
      auto source = make();
      vtkNew<vtkJitterCorrectionFilter> filter;
      filter->SetInputConnection(source->GetOutputPort());
      filter->SetInterpolationMethod(method);
      std::vector<double> all;
      for (const double t : source->Times)
      {
        filter->UpdateTimeStep(t);
        auto* points = vtkDoubleArray::SafeDownCast(filter->GetOutput()->GetPoints()->GetData());
        all.insert(all.end(), points->GetPointer(0), points->GetPointer(0) + 3 * 40);
      }
      const vtkIdType count = Count(filter->GetOutput(), "NumberOfCorrectedPoints");
      // The artifact table: first pose, joint and last pose of every row, which must be in
      // pose, then joint, order whatever thread listed them.
      std::vector<vtkIdType> rows;
      vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
      ASSERT_NE(table, nullptr);
      for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
      {
        rows.push_back(table->GetValueByName(r, "FirstPose").ToLongLong());
        rows.push_back(table->GetValueByName(r, "Joint").ToLongLong());
        rows.push_back(table->GetValueByName(r, "LastPose").ToLongLong());
        if (r > 0)
        {
          const auto* previous = rows.data() + 3 * (r - 1);
          const auto* current = rows.data() + 3 * r;
          EXPECT_TRUE(
            previous[0] < current[0] || (previous[0] == current[0] && previous[1] < current[1]))
            << "method " << method << ", " << threads << " threads, row " << r;
        }
      }
      if (threads == 1)
      {
        reference = all;
        referenceRows = rows;
        referenceCount = count;
        EXPECT_GT(count, 0) << "method " << method;
        EXPECT_GT(rows.size(), 3u * 40) << "method " << method; // events of many joints
      }
      else
      {
        EXPECT_EQ(all, reference) << "method " << method << ", " << threads << " threads";
        EXPECT_EQ(rows, referenceRows) << "method " << method << ", " << threads << " threads";
        EXPECT_EQ(count, referenceCount) << "method " << method << ", " << threads << " threads";
      }
    }
  }
  vtkSMPTools::SetBackend(backend.c_str());
}

TEST(FilterPipeline, NoJointsIsAnError)
{
  Pipeline pipeline;
  pipeline.Source->Joints = 0;
  pipeline.Source->Positions.clear();
  EXPECT_EQ(pipeline.At(0)->GetNumberOfPoints(), 0);
  ASSERT_EQ(pipeline.Messages->Errors.size(), 1u);
  EXPECT_NE(pipeline.Messages->Errors[0].find("no points"), std::string::npos);
}

TEST(FilterPipeline, PrintSelfListsTheProperties)
{
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetWindow(7);
  std::ostringstream text;
  filter->Print(text);
  EXPECT_NE(text.str().find("Window: 7"), std::string::npos);
  EXPECT_NE(text.str().find("VelocityThreshold: 1 m/s"), std::string::npos);
}

} // namespace
