// SPDX-License-Identifier: BSD-3-Clause
// A property change after a correction, on one thread and on several: the filter puts the
// input back and corrects again, and must show what a new filter given the same
// properties shows, to the bit: every pose's points, the totals, the artifact list and the
// input positions kept beside. With originals upstream (a file's reader) and in the undo
// log (a recording taken step by step).
#include "FormatRegistry.h"
#include "JointTable.h"
#include "PipelineTestUtilities.h"
#include "TemporaryFolder.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointArrays.h"
#include "vtkJointSequenceReader.h"

#include "vtkAbstractArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{

constexpr std::size_t Poses = 1500;
constexpr std::size_t Joints = 24;

// Joints drifting slowly, with twitches of one to three poses, jumps, and missing samples
// (NaN coordinates, and exact zeros for TreatZerosAsMissing).
jitter::JointTable MakeRecording()
{
  jitter::JointTable table;
  for (std::size_t j = 0; j < Joints; ++j)
  {
    table.JointNames.push_back("Joint" + std::to_string(j));
  }
  table.Times.resize(Poses);
  table.Positions.resize(Poses * Joints * 3);
  for (std::size_t p = 0; p < Poses; ++p)
  {
    table.Times[p] = static_cast<double>(p) / 120.0;
    for (std::size_t j = 0; j < Joints; ++j)
    {
      double* xyz = table.Positions.data() + (p * Joints + j) * 3;
      const std::size_t phase = (p * 7 + j * 13) % 41;
      const double twitch = phase < 1 + j % 3 ? 0.25 : 0.0;
      const double jump = 0.3 * static_cast<double>((p + 11 * j) / 173);
      xyz[0] = 0.001 * static_cast<double>(p) + twitch + jump;
      xyz[1] = static_cast<double>(j) + 0.002 * std::sin(0.01 * static_cast<double>(p));
      xyz[2] = 1.0 + (phase == 20 ? 0.05 : 0.0);
      if ((p * 5 + j) % 211 == 3)
      {
        xyz[1] = std::numeric_limits<double>::quiet_NaN();
      }
      if ((p * 3 + j * 7) % 257 == 9)
      {
        xyz[0] = xyz[1] = xyz[2] = 0.0;
      }
    }
  }
  return table;
}

// What a filter shows: the points of every fifth pose (to the bit), the totals, and the
// artifact rows; the input positions kept, when they are.
struct Shown
{
  std::vector<double> Points;
  std::vector<double> Inputs;
  std::vector<long long> Totals;
  std::vector<long long> Rows;
  std::vector<std::string> Names; // the artifact rows' joint names and types
  std::vector<double> Peaks;
};

long long Total(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? static_cast<long long>(array->GetTuple1(0)) : -1;
}

Shown Show(vtkJitterCorrectionFilter* filter, const std::vector<double>& times)
{
  Shown shown;
  for (std::size_t p = 0; p < times.size(); p += 5)
  {
    filter->UpdateTimeStep(times[p]);
    vtkPolyData* output = filter->GetOutput();
    auto* points = vtkDoubleArray::SafeDownCast(output->GetPoints()->GetData());
    EXPECT_NE(points, nullptr);
    if (!points)
    {
      return shown;
    }
    shown.Points.insert(shown.Points.end(), points->GetPointer(0),
      points->GetPointer(0) + 3 * output->GetNumberOfPoints());
    if (auto* inputs = vtkDoubleArray::SafeDownCast(
          output->GetPointData()->GetArray(vtkJointArrays::InputPosition)))
    {
      shown.Inputs.insert(shown.Inputs.end(), inputs->GetPointer(0),
        inputs->GetPointer(0) + 3 * output->GetNumberOfPoints());
    }
  }
  vtkPolyData* output = filter->GetOutput();
  for (const char* name : { "NumberOfTwitches", "NumberOfJumps", "NumberOfCorrectedPoints" })
  {
    shown.Totals.push_back(Total(output, name));
  }
  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  for (vtkIdType r = 0; table && r < table->GetNumberOfRows(); ++r)
  {
    for (const char* column : { "Joint", "FirstPose", "LastPose" })
    {
      shown.Rows.push_back(table->GetValueByName(r, column).ToLongLong());
    }
    for (const char* column : { vtkJointArrays::JointName, "Type" })
    {
      shown.Names.push_back(table->GetValueByName(r, column).ToString());
    }
    for (const char* column : { "PeakSpeed", "StartTime", "EndTime", "VelocityThreshold" })
    {
      shown.Peaks.push_back(table->GetValueByName(r, column).ToDouble());
    }
  }
  return shown;
}

// The same values to the bit, NaN included.
void ExpectSameBits(const std::vector<double>& a, const std::vector<double>& b, const char* what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0)
      << what << " " << i << ": " << a[i] << " and " << b[i];
  }
}

using Configure = std::function<void(vtkJitterCorrectionFilter*)>;

// The properties changed one after the other, each on top of the ones before.
const std::vector<Configure>& Changes()
{
  static const std::vector<Configure> changes = {
    [](vtkJitterCorrectionFilter*) {},
    [](vtkJitterCorrectionFilter* f) { f->SetVelocityThreshold(0.6); },
    [](vtkJitterCorrectionFilter* f) { f->SetTreatZerosAsMissing(1); },
    [](vtkJitterCorrectionFilter* f)
    { f->SetInterpolationMethod(vtkJitterCorrectionFilter::PCHIP); },
    [](vtkJitterCorrectionFilter* f) { f->SetKeepInputPositions(1); },
    [](vtkJitterCorrectionFilter* f) { f->SetWindow(1.0); }, // holds
    [](vtkJitterCorrectionFilter* f)
    {
      f->SetWindow(7.0);
      f->SetInterpolationMethod(vtkJitterCorrectionFilter::DEFAULT);
      f->AddJointParameters("Joint3", "0.3", "3");
    },
    [](vtkJitterCorrectionFilter* f) { f->SetVelocityThreshold(3.0); },
  };
  return changes;
}

class PropertyChangeOnThreads : public testing::TestWithParam<int>
{
protected:
  void SetUp() override
  {
    this->Backend = vtkSMPTools::GetBackend();
    ASSERT_TRUE(vtkSMPTools::SetBackend("STDThread"));
  }
  void TearDown() override { vtkSMPTools::SetBackend(this->Backend.c_str()); }

  // Each change on `corrected` (one filter, corrected again and again) against a new
  // filter on `fresh()` given every change so far, on one thread.
  void Check(vtkAlgorithm* upstream, const std::function<vtkSmartPointer<vtkAlgorithm>()>& fresh,
    const std::vector<double>& times)
  {
    vtkNew<vtkJitterCorrectionFilter> corrected;
    corrected->SetInputConnection(upstream->GetOutputPort());
    for (std::size_t c = 0; c < Changes().size(); ++c)
    {
      SCOPED_TRACE(testing::Message() << GetParam() << " threads, change " << c);
      vtkSMPTools::Initialize(GetParam());
      Changes()[c](corrected);
      // Every other change, a consumer holds the last artifact list's columns: they must
      // stay as they were (the filter writes new ones); otherwise the filter may write
      // the new list into them.
      std::vector<vtkSmartPointer<vtkAbstractArray>> held;
      std::vector<std::string> heldValues;
      vtkTable* last = vtkTable::SafeDownCast(corrected->GetOutputDataObject(1));
      for (vtkIdType k = 0; c % 2 == 1 && last && k < last->GetNumberOfColumns(); ++k)
      {
        held.emplace_back(last->GetColumn(k));
        for (vtkIdType r = 0; r < held.back()->GetNumberOfValues(); ++r)
        {
          heldValues.push_back(held.back()->GetVariantValue(r).ToString());
        }
      }
      const Shown again = Show(corrected, times);
      std::size_t v = 0;
      for (const auto& array : held)
      {
        for (vtkIdType r = 0; r < array->GetNumberOfValues(); ++r, ++v)
        {
          ASSERT_EQ(array->GetVariantValue(r).ToString(), heldValues[v]) << array->GetName();
        }
      }
      EXPECT_EQ(v, heldValues.size());
      vtkSMPTools::Initialize(1);
      const vtkSmartPointer<vtkAlgorithm> source = fresh();
      vtkNew<vtkJitterCorrectionFilter> anew;
      anew->SetInputConnection(source->GetOutputPort());
      for (std::size_t k = 0; k <= c; ++k)
      {
        Changes()[k](anew);
      }
      const Shown expected = Show(anew, times);
      ExpectSameBits(again.Points, expected.Points, "point");
      ExpectSameBits(again.Inputs, expected.Inputs, "input position");
      EXPECT_EQ(again.Totals, expected.Totals);
      EXPECT_EQ(again.Rows, expected.Rows);
      EXPECT_EQ(again.Names, expected.Names);
      ExpectSameBits(again.Peaks, expected.Peaks, "artifact value");
      EXPECT_GT(expected.Rows.size(), 3u * Joints);
    }
  }

  std::string Backend;
};

TEST_P(PropertyChangeOnThreads, FromAFileGivesWhatANewFilterGives)
{
  jitter_testing::TemporaryFolder folder;
  const std::string file = folder.File("dirty.tsv");
  const jitter::JointTable table = MakeRecording();
  jitter::WriteJointTableFile(file, table);
  auto reader = [&file]
  {
    auto r = vtkSmartPointer<vtkJointSequenceReader>::New();
    r->SetFileName(file.c_str());
    return vtkSmartPointer<vtkAlgorithm>(r);
  };
  const vtkSmartPointer<vtkAlgorithm> upstream = reader();
  this->Check(upstream, reader, table.Times);
}

TEST_P(PropertyChangeOnThreads, TakenStepByStepGivesWhatANewFilterGives)
{
  const jitter::JointTable table = MakeRecording();
  auto source = [&table]
  {
    auto s = vtkSmartPointer<jitter_testing::CountingJointSource>::New();
    s->Times = table.Times;
    s->Positions = table.Positions;
    s->Joints = Joints;
    return vtkSmartPointer<vtkAlgorithm>(s);
  };
  const vtkSmartPointer<vtkAlgorithm> upstream = source();
  this->Check(upstream, source, table.Times);
}

INSTANTIATE_TEST_SUITE_P(Threads, PropertyChangeOnThreads, testing::Values(1, 2, 3),
  [](const testing::TestParamInfo<int>& threads) { return std::to_string(threads.param); });

// The values of every column of `table`, as text.
std::vector<std::string> ColumnValues(vtkTable* table)
{
  std::vector<std::string> values;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    vtkAbstractArray* column = table->GetColumn(c);
    for (vtkIdType r = 0; r < column->GetNumberOfValues(); ++r)
    {
      values.push_back(column->GetVariantValue(r).ToString());
    }
  }
  return values;
}

// ParaView's pipeline keeps a shallow copy of each output port's data (its post filter's
// output) until it executes again, after the filter: the artifact table's columns are held
// during the next correction. That correction writes new columns and leaves the held ones as
// they were; the one after it writes into the columns let go by then. So two sets of columns
// serve in turn, and no new one is made after the second correction; each table is the one a
// new filter makes.
TEST(ArtifactTableHeldDownstream, TwoSetsOfColumnsServeInTurn)
{
  jitter_testing::TemporaryFolder folder;
  const std::string file = folder.File("dirty.tsv");
  const jitter::JointTable table = MakeRecording();
  jitter::WriteJointTableFile(file, table);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkTable> downstream;
  // Thresholds with more and fewer artifacts in turn: the columns written again grow and
  // shrink.
  const double thresholds[] = { 1.0, 0.6, 1.0, 0.6, 0.8, 1.0, 0.6 };
  std::vector<std::vector<vtkAbstractArray*>> columns;
  for (const double threshold : thresholds)
  {
    SCOPED_TRACE(testing::Message() << "change " << columns.size() << ", " << threshold << " m/s");
    filter->SetVelocityThreshold(threshold);
    const std::vector<std::string> held = ColumnValues(downstream);
    const Shown shown = Show(filter, table.Times);
    EXPECT_EQ(ColumnValues(downstream), held);
    vtkTable* artifacts = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
    ASSERT_NE(artifacts, nullptr);
    ASSERT_GT(artifacts->GetNumberOfColumns(), 0);
    columns.emplace_back();
    for (vtkIdType c = 0; c < artifacts->GetNumberOfColumns(); ++c)
    {
      columns.back().push_back(artifacts->GetColumn(c));
    }

    vtkNew<vtkJointSequenceReader> anewReader;
    anewReader->SetFileName(file.c_str());
    vtkNew<vtkJitterCorrectionFilter> anew;
    anew->SetInputConnection(anewReader->GetOutputPort());
    anew->SetVelocityThreshold(threshold);
    const Shown expected = Show(anew, table.Times);
    EXPECT_EQ(shown.Rows, expected.Rows);
    EXPECT_EQ(shown.Names, expected.Names);
    ExpectSameBits(shown.Peaks, expected.Peaks, "artifact value");
    EXPECT_GT(expected.Rows.size(), 3u * Joints);

    downstream->ShallowCopy(artifacts);
  }
  for (std::size_t c = 1; c < columns.size(); ++c)
  {
    for (vtkAbstractArray* column : columns[c])
    {
      EXPECT_EQ(std::count(columns[c - 1].begin(), columns[c - 1].end(), column), 0)
        << "change " << c << " wrote into a column held downstream";
    }
    if (c >= 2)
    {
      EXPECT_EQ(columns[c], columns[c - 2]) << "change " << c << " made new columns";
    }
  }
}

} // namespace
