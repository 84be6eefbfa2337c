// SPDX-License-Identifier: BSD-3-Clause
// A property change after a correction, on one thread and on several: the filter puts the
// input back and corrects again, and must show what a new filter given the same
// properties shows, to the bit: every pose's points, the totals, the artifact list and the
// input positions kept beside. With originals upstream (a file's reader) and in the undo
// log (a recording taken step by step).
#include "FileContents.h"
#include "FormatRegistry.h"
#include "JointTable.h"
#include "PipelineTestUtilities.h"
#include "TemporaryFolder.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointArrays.h"
#include "vtkJointRecordingInBlocks.h"
#include "vtkJointRecordingKeys.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"

#include "vtkAbstractArray.h"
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

// The filter keeps its own copy of a recording by blocks of joints, one a thread, so that
// the threads correcting them never share a row; a consumer of the whole recording (the
// writer, another filter) is handed it pose-major. On threads, against one thread (where
// the copy is pose-major).
class BlocksOfJoints : public testing::Test
{
protected:
  void SetUp() override
  {
    this->Backend = vtkSMPTools::GetBackend();
    ASSERT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    this->File = this->Folder.File("dirty.tsv");
    this->Table = MakeRecording();
    jitter::WriteJointTableFile(this->File, this->Table);
  }
  void TearDown() override
  {
    vtkSMPTools::Initialize(0);
    vtkSMPTools::SetBackend(this->Backend.c_str());
  }

  vtkSmartPointer<vtkJointSequenceReader> Reader() const
  {
    auto reader = vtkSmartPointer<vtkJointSequenceReader>::New();
    reader->SetFileName(this->File.c_str());
    return reader;
  }

  std::string Backend;
  jitter_testing::TemporaryFolder Folder;
  std::string File;
  jitter::JointTable Table;
};

// What the filter's output hands on as the whole recording, and how.
vtkDoubleArray* HandedOn(vtkJitterCorrectionFilter* filter, std::string& kind)
{
  vtkObjectBase* attached =
    filter->GetOutput()->GetInformation()->Get(vtkJointRecordingKeys::POSITIONS());
  kind = attached ? attached->GetClassName() : "nothing";
  int first = -1;
  int total = -1;
  return vtkJointRecordingKeys::Find(filter->GetOutputInformation(0), static_cast<long long>(Poses),
    static_cast<long long>(Joints), first, total);
}

TEST_F(BlocksOfJoints, TheWholeRecordingIsHandedOnPoseMajor)
{
  for (const int threads : { 1, 2, 3 })
  {
    SCOPED_TRACE(testing::Message() << threads << " threads");
    vtkSMPTools::Initialize(threads);
    const auto reader = this->Reader();
    vtkNew<vtkJitterCorrectionFilter> filter;
    filter->SetInputConnection(reader->GetOutputPort());
    filter->SetKeepInputPositions(1);
    filter->UpdateTimeStep(this->Table.Times[0]);
    std::string kind;
    vtkDoubleArray* all = HandedOn(filter, kind);
    ASSERT_NE(all, nullptr);
    // Kept by blocks on threads: the pose-major array is made when first asked for, once.
    EXPECT_EQ(kind, threads == 1 ? "vtkDoubleArray" : "vtkJointRecordingInBlocks");
    EXPECT_EQ(HandedOn(filter, kind), all);
    ASSERT_EQ(all->GetNumberOfTuples(), static_cast<vtkIdType>(Poses * Joints));
    // Every pose as the filter shows it, and as a filter on one thread shows it.
    const Shown shown = Show(filter, this->Table.Times);
    std::vector<double> everyFifth;
    for (std::size_t p = 0; p < Poses; p += 5)
    {
      everyFifth.insert(everyFifth.end(), all->GetPointer(0) + p * Joints * 3,
        all->GetPointer(0) + (p + 1) * Joints * 3);
    }
    ExpectSameBits(everyFifth, shown.Points, "handed-on point");
    std::size_t corrected = 0;
    for (std::size_t i = 0; i < shown.Points.size(); ++i)
    {
      corrected += std::memcmp(&shown.Points[i], &shown.Inputs[i], sizeof(double)) != 0 ? 1 : 0;
    }
    EXPECT_GT(corrected, 100u);

    // A property change: the recording handed on is the new correction.
    filter->SetVelocityThreshold(0.6);
    filter->UpdateTimeStep(this->Table.Times[0]);
    vtkDoubleArray* again = HandedOn(filter, kind);
    ASSERT_NE(again, nullptr);
    const Shown changed = Show(filter, this->Table.Times);
    everyFifth.clear();
    for (std::size_t p = 0; p < Poses; p += 5)
    {
      everyFifth.insert(everyFifth.end(), again->GetPointer(0) + p * Joints * 3,
        again->GetPointer(0) + (p + 1) * Joints * 3);
    }
    ExpectSameBits(everyFifth, changed.Points, "handed-on point after the change");
    EXPECT_NE(changed.Points, shown.Points);
  }
}

TEST_F(BlocksOfJoints, WrittenFilesAreTheSameOnThreads)
{
  std::vector<std::string> written;
  for (const int threads : { 1, 2, 3 })
  {
    vtkSMPTools::Initialize(threads);
    const auto reader = this->Reader();
    vtkNew<vtkJitterCorrectionFilter> filter;
    filter->SetInputConnection(reader->GetOutputPort());
    filter->SetVelocityThreshold(0.8);
    // A filter after it takes the corrected recording whole and corrects it again.
    vtkNew<vtkJitterCorrectionFilter> second;
    second->SetInputConnection(filter->GetOutputPort());
    second->SetInterpolationMethod(vtkJitterCorrectionFilter::PCHIP);
    second->SetVelocityThreshold(0.5);
    for (vtkAlgorithm* last :
      { static_cast<vtkAlgorithm*>(filter), static_cast<vtkAlgorithm*>(second) })
    {
      const std::string out = this->Folder.File(
        "out" + std::to_string(threads) + "_" + std::to_string(written.size()) + ".tsv");
      vtkNew<vtkJointSequenceWriter> writer;
      writer->SetInputConnection(last->GetOutputPort());
      writer->SetFileName(out.c_str());
      ASSERT_EQ(writer->Write(), 1) << out;
      written.push_back(jitter_testing::ReadFileBytes(out));
      // Kept by blocks, the recording is written from them: no pose-major copy is made.
      auto* inBlocks = vtkJointRecordingInBlocks::SafeDownCast(
        vtkAlgorithm::SafeDownCast(last)->GetOutputDataObject(0)->GetInformation()->Get(
          vtkJointRecordingKeys::POSITIONS()));
      EXPECT_EQ(inBlocks != nullptr, threads > 1) << out;
      if (inBlocks && last == filter.GetPointer())
      {
        EXPECT_FALSE(inBlocks->IsPoseMajorMade()) << out;
      }
    }
  }
  ASSERT_EQ(written.size(), 6u);
  EXPECT_NE(written[0], written[1]); // corrected again, differently
  for (std::size_t k = 2; k < written.size(); ++k)
  {
    EXPECT_TRUE(written[k] == written[k % 2]) << "file " << k << " differs from one thread's";
  }
  // And the correction is there: not the input written back.
  EXPECT_FALSE(written[0] == jitter_testing::ReadFileBytes(this->File));
}

TEST_F(BlocksOfJoints, FewerOrMoreThreadsThanBlocksLaterGiveTheSameCorrection)
{
  // Kept in two blocks, corrected on one thread (both blocks in turn), then three and
  // four (the blocks split between them), then two again.
  vtkSMPTools::Initialize(2);
  const auto reader = this->Reader();
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->UpdateTimeStep(this->Table.Times[0]);
  std::string kind;
  ASSERT_NE(HandedOn(filter, kind), nullptr);
  ASSERT_EQ(kind, "vtkJointRecordingInBlocks");
  const double thresholds[] = { 0.6, 1.2, 0.7, 0.9 };
  const int threads[] = { 1, 3, 4, 2 };
  for (int k = 0; k < 4; ++k)
  {
    SCOPED_TRACE(testing::Message() << threads[k] << " threads, " << thresholds[k] << " m/s");
    vtkSMPTools::Initialize(threads[k]);
    filter->SetVelocityThreshold(thresholds[k]);
    const Shown shown = Show(filter, this->Table.Times);
    vtkSMPTools::Initialize(1);
    const auto anewReader = this->Reader();
    vtkNew<vtkJitterCorrectionFilter> anew;
    anew->SetInputConnection(anewReader->GetOutputPort());
    anew->SetVelocityThreshold(thresholds[k]);
    const Shown expected = Show(anew, this->Table.Times);
    ExpectSameBits(shown.Points, expected.Points, "point");
    EXPECT_EQ(shown.Totals, expected.Totals);
    EXPECT_EQ(shown.Rows, expected.Rows);
    EXPECT_GT(expected.Rows.size(), 3u * Joints);
  }
}

} // namespace
