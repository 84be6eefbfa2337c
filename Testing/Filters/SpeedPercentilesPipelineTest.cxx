// SPDX-License-Identifier: BSD-3-Clause
// Output port 2, the speed percentiles of each joint: the input's speeds, computed here
// the plain way from the file (sort, then blend the ranks as NumPy does), each joint with
// the threshold it is corrected with; in metres per second whatever the length unit.
#include "FormatRegistry.h"
#include "GoldenCases.h"
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVariant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{

using jitter_testing::GoldenCase;

double RankBlend(const std::vector<double>& sorted, double q)
{
  const double rank = q / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto low = static_cast<std::size_t>(rank);
  const std::size_t high = std::min(low + 1, sorted.size() - 1);
  return sorted[low] + (sorted[high] - sorted[low]) * (rank - static_cast<double>(low));
}

// The speeds of joint j between consecutive poses, in m/s, none across a missing sample.
std::vector<double> SortedSpeeds(const jitter::JointTable& table, std::size_t j, double scale)
{
  std::vector<double> speeds;
  const std::size_t joints = table.Joints();
  for (std::size_t p = 1; p < table.Poses(); ++p)
  {
    const double* a = &table.Positions[((p - 1) * joints + j) * 3];
    const double* b = &table.Positions[(p * joints + j) * 3];
    if (std::isnan(a[0]) || std::isnan(b[0]))
    {
      continue;
    }
    const double d = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                               (b[2] - a[2]) * (b[2] - a[2]));
    speeds.push_back(scale * d / (table.Times[p] - table.Times[p - 1]));
  }
  std::sort(speeds.begin(), speeds.end());
  return speeds;
}

template<typename Array>
Array* Column(vtkTable* table, const char* name)
{
  return Array::SafeDownCast(table->GetColumnByName(name));
}

void ExpectClose(double actual, double expected, const std::string& what)
{
  EXPECT_NEAR(actual, expected, 1e-12 * std::max(1.0, std::fabs(expected))) << what;
}

} // namespace

TEST(SpeedPercentilesPipeline, EachJointsInputSpeedsWithItsOwnThreshold)
{
  const GoldenCase c = jitter_testing::LoadGoldenCases("default").front();
  const jitter::JointTable input = jitter::ReadJointTableFile(c.Input);
  ASSERT_GE(input.Joints(), 3u);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(c.Input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetVelocityThreshold(0.5);
  filter->AddJointParameters(input.JointNames[1].c_str(), "2.5", "");
  filter->SetJointStatus(input.JointNames[2].c_str(), 0);
  vtkNew<jitter_testing::MessageObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->UpdateTimeStep(input.Times[0]);
  ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();

  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(2));
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->GetNumberOfRows(), static_cast<vtkIdType>(input.Joints()));
  auto* joint = Column<vtkIdTypeArray>(table, "Joint");
  auto* name = Column<vtkStringArray>(table, "JointName");
  auto* corrected = Column<vtkUnsignedCharArray>(table, "Corrected");
  auto* measured = Column<vtkIdTypeArray>(table, "MeasuredSteps");
  auto* threshold = Column<vtkDoubleArray>(table, "VelocityThreshold");
  auto* above = Column<vtkIdTypeArray>(table, "StepsAboveThreshold");
  auto* maximum = Column<vtkDoubleArray>(table, "Maximum");
  const char* percentileNames[] = { "Percentile50", "Percentile90", "Percentile99",
    "Percentile99_9" };
  const double ranks[] = { 50, 90, 99, 99.9 };
  ASSERT_TRUE(joint && name && corrected && measured && threshold && above && maximum);
  for (std::size_t j = 0; j < input.Joints(); ++j)
  {
    const auto r = static_cast<vtkIdType>(j);
    const std::vector<double> speeds = SortedSpeeds(input, j, 1.0);
    ASSERT_FALSE(speeds.empty());
    const double own = j == 1 ? 2.5 : 0.5;
    EXPECT_EQ(joint->GetValue(r), r);
    EXPECT_EQ(name->GetValue(r), input.JointNames[j]);
    EXPECT_EQ(corrected->GetValue(r), j == 2 ? 0 : 1) << j;
    EXPECT_EQ(measured->GetValue(r), static_cast<vtkIdType>(speeds.size())) << j;
    EXPECT_EQ(threshold->GetValue(r), own) << j;
    EXPECT_EQ(above->GetValue(r),
      std::count_if(speeds.begin(), speeds.end(), [own](double v) { return v > own; }))
      << j;
    EXPECT_EQ(maximum->GetValue(r), speeds.back()) << j;
    for (int k = 0; k < 4; ++k)
    {
      auto* column = Column<vtkDoubleArray>(table, percentileNames[k]);
      ASSERT_NE(column, nullptr) << percentileNames[k];
      ExpectClose(column->GetValue(r), RankBlend(speeds, ranks[k]),
        input.JointNames[j] + " " + percentileNames[k]);
    }
  }

  // The input's speeds, not the corrected ones: the same at every time, after the correction.
  const double firstMaximum = maximum->GetValue(0);
  filter->UpdateTimeStep(input.Times[input.Poses() / 2]);
  table = vtkTable::SafeDownCast(filter->GetOutputDataObject(2));
  EXPECT_EQ(Column<vtkDoubleArray>(table, "Maximum")->GetValue(0), firstMaximum);
  EXPECT_GT(filter->GetNumberOfCorrections(), 0);
}

TEST(SpeedPercentilesPipeline, InMetresPerSecondFromMillimetres)
{
  vtkNew<jitter_testing::CountingJointSource> source;
  source->Times = { 0.0, 0.5, 1.0, 1.5 };
  source->Joints = 1;
  source->Positions = { 0, 0, 0, 300, 400, 0, 300, 400, 0, 0, 0, 0 }; // 500 mm steps
  source->LengthUnit = "mm";
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetVelocityThreshold(0.9);
  filter->UpdateTimeStep(0.0);
  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(2));
  ASSERT_EQ(table->GetNumberOfRows(), 1);
  // Speeds 1, 0, 1 m/s.
  EXPECT_EQ(Column<vtkDoubleArray>(table, "Maximum")->GetValue(0), 1.0);
  EXPECT_EQ(Column<vtkDoubleArray>(table, "Percentile50")->GetValue(0), 1.0);
  EXPECT_EQ(Column<vtkIdTypeArray>(table, "StepsAboveThreshold")->GetValue(0), 2);
  EXPECT_EQ(Column<vtkIdTypeArray>(table, "MeasuredSteps")->GetValue(0), 3);
}

TEST(SpeedPercentilesPipeline, EmptyWhenTheRecordingIsRefused)
{
  const GoldenCase c = jitter_testing::LoadGoldenCases("default").front();
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(c.Input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<jitter_testing::MessageObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->UpdateTimeStep(0.0);
  ASSERT_GT(vtkTable::SafeDownCast(filter->GetOutputDataObject(2))->GetNumberOfRows(), 0);
  filter->AddJointParameters("NoSuchJoint", "2", "");
  filter->UpdateTimeStep(0.0);
  EXPECT_FALSE(messages->Errors.empty());
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(2))->GetNumberOfRows(), 0);
}

namespace
{

// Every value of every column of `table`, as text, row by row.
std::vector<std::string> Cells(vtkTable* table)
{
  std::vector<std::string> cells;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    cells.emplace_back(table->GetColumnName(c));
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      cells.push_back(table->GetValue(r, c).ToString());
    }
  }
  return cells;
}

std::vector<std::string> ColumnNames(vtkTable* table)
{
  std::vector<std::string> names;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    names.emplace_back(table->GetColumnName(c));
  }
  return names;
}

} // namespace

// The artifact list and the speed summary, each left out on request: their tables keep
// their columns with no rows, the corrected recording is the same, and asked for again
// they are what a new filter gives.
TEST(SpeedPercentilesPipeline, TheArtifactListAndTheSpeedsAreMadeOnlyWhenAskedFor)
{
  const GoldenCase c = jitter_testing::LoadGoldenCases("default").front();
  auto connect = [&c](vtkJointSequenceReader* reader, vtkJitterCorrectionFilter* filter)
  {
    reader->SetFileName(c.Input.c_str());
    filter->SetInputConnection(reader->GetOutputPort());
    filter->SetVelocityThreshold(c.VelocityThreshold);
    filter->SetWindow(c.Window);
  };
  vtkNew<vtkJointSequenceReader> fullReader;
  vtkNew<vtkJitterCorrectionFilter> full;
  connect(fullReader, full);
  EXPECT_EQ(full->GetListArtifacts(), 1);
  EXPECT_EQ(full->GetSummarizeSpeeds(), 1);
  full->UpdateTimeStep(0.0);
  vtkTable* fullEvents = vtkTable::SafeDownCast(full->GetOutputDataObject(1));
  vtkTable* fullSpeeds = vtkTable::SafeDownCast(full->GetOutputDataObject(2));
  ASSERT_GT(fullEvents->GetNumberOfRows(), 0);
  ASSERT_GT(fullSpeeds->GetNumberOfRows(), 0);

  vtkNew<vtkJointSequenceReader> reader;
  vtkNew<vtkJitterCorrectionFilter> filter;
  connect(reader, filter);
  filter->ListArtifactsOff();
  filter->SummarizeSpeedsOff();
  vtkNew<jitter_testing::MessageObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  const jitter::JointTable input = jitter::ReadJointTableFile(c.Input);
  for (std::size_t step = 0; step < input.Poses(); step += input.Poses() / 7 + 1)
  {
    const double time = input.Times[step];
    filter->UpdateTimeStep(time);
    full->UpdateTimeStep(time);
    ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
    vtkPolyData* lean = filter->GetOutput();
    vtkPolyData* whole = full->GetOutput();
    ASSERT_EQ(lean->GetNumberOfPoints(), whole->GetNumberOfPoints());
    for (vtkIdType p = 0; p < lean->GetNumberOfPoints(); ++p)
    {
      double a[3], b[3];
      lean->GetPoint(p, a);
      whole->GetPoint(p, b);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(a[k], b[k]) << "step " << step << " point " << p;
      }
    }
    for (const char* total : { "NumberOfJumps", "NumberOfTwitches", "NumberOfCorrectedPoints" })
    {
      EXPECT_EQ(lean->GetFieldData()->GetArray(total)->GetTuple1(0),
        whole->GetFieldData()->GetArray(total)->GetTuple1(0))
        << total;
    }
  }
  vtkTable* events = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  vtkTable* speeds = vtkTable::SafeDownCast(filter->GetOutputDataObject(2));
  EXPECT_EQ(events->GetNumberOfRows(), 0);
  EXPECT_EQ(speeds->GetNumberOfRows(), 0);
  EXPECT_EQ(ColumnNames(events), ColumnNames(fullEvents));
  EXPECT_EQ(ColumnNames(speeds), ColumnNames(fullSpeeds));

  // Asked for again: the same rows as the filter that always made them.
  filter->ListArtifactsOn();
  filter->UpdateTimeStep(0.0);
  EXPECT_EQ(Cells(vtkTable::SafeDownCast(filter->GetOutputDataObject(1))), Cells(fullEvents));
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(2))->GetNumberOfRows(), 0);
  filter->SummarizeSpeedsOn();
  filter->UpdateTimeStep(0.0);
  EXPECT_EQ(Cells(vtkTable::SafeDownCast(filter->GetOutputDataObject(2))), Cells(fullSpeeds));
  EXPECT_EQ(Cells(vtkTable::SafeDownCast(filter->GetOutputDataObject(1))), Cells(fullEvents));
}
