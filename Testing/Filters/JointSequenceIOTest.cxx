// SPDX-License-Identifier: BSD-3-Clause
// vtkJointSequenceReader and vtkJointSequenceWriter: what the reader outputs, how it
// reports a bad file, and that a write then read gives back the same recording bit for bit
// without ever leaving a half-written file.
#include "FileContents.h"
#include "FormatRegistry.h"
#include "GoldenCases.h"
#include "PipelineTestUtilities.h"
#include "TemporaryFolder.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointRecordingKeys.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace
{

std::string GoldenInput()
{
  return jitter_testing::GoldenDirectory() + "/steady30.tsv";
}

using jitter_testing::TemporaryFolder;

bool Exists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

TEST(JointSequenceReader, OutputsOneTemporalPointPerJoint)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(GoldenInput().c_str());
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  EXPECT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 400);
  EXPECT_EQ(reader->GetNumberOfPoses(), 400);
  EXPECT_EQ(reader->GetNumberOfJoints(), 5);
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  EXPECT_DOUBLE_EQ(range[0], 0.0);

  const double t1 = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[1];
  reader->UpdateTimeStep(t1);
  vtkPolyData* output = reader->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), 5);
  EXPECT_EQ(output->GetNumberOfVerts(), 5);
  EXPECT_EQ(output->GetPoints()->GetDataType(), VTK_DOUBLE);
  double xyz[3];
  output->GetPoint(0, xyz);
  EXPECT_EQ(xyz[0], -0.5904124165621811); // second row, Head_X, exactly
  auto* names = vtkStringArray::SafeDownCast(output->GetPointData()->GetAbstractArray("JointName"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(0), "Head");
  EXPECT_EQ(names->GetValue(4), "FootLeft");
  auto* unit = vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("LengthUnit"));
  ASSERT_NE(unit, nullptr);
  EXPECT_EQ(unit->GetValue(0), "m");
  EXPECT_EQ(output->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), t1);
}

TEST(JointSequenceReader, CanReadFileRecognisesJointTables)
{
  TemporaryFolder folder;
  vtkNew<vtkJointSequenceReader> reader;
  EXPECT_EQ(reader->CanReadFile(GoldenInput().c_str()), 1);
  jitter_testing::WriteFileBytes(
    folder.File("meta.tsv"), "Subject\tS1\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n");
  EXPECT_EQ(reader->CanReadFile(folder.File("meta.tsv").c_str()), 1);
  jitter_testing::WriteFileBytes(folder.File("other.csv"), "a,b,c\n1,2,3\n");
  EXPECT_EQ(reader->CanReadFile(folder.File("other.csv").c_str()), 0);
  EXPECT_EQ(reader->CanReadFile(folder.File("missing.tsv").c_str()), 0);
}

TEST(JointSequenceReader, MalformedFileIsAnErrorNamingFileAndLine)
{
  TemporaryFolder folder;
  const std::string path = folder.File("ragged.tsv");
  jitter_testing::WriteFileBytes(path, "Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n0.1\t1\t2\n");
  vtkNew<vtkJointSequenceReader> reader;
  vtkNew<jitter_testing::MessageObserver> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->SetFileName(path.c_str());
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->Update();
  ASSERT_FALSE(messages->Errors.empty());
  EXPECT_NE(messages->Errors[0].find(path + ": line 3: expected 4 cells"), std::string::npos)
    << messages->Errors[0];
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetNumberOfPoses(), 0);
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::FileFormatError);
  EXPECT_EQ(messages->Errors.size(), 1u) << messages->AllErrors(); // one clear message
  EXPECT_EQ(jitter_testing::ReadFileBytes(path),
    "Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n0.1\t1\t2\n"); // untouched
}

TEST(JointSequenceReader, MissingFileNameAndDirectoryAreErrors)
{
  vtkNew<vtkJointSequenceReader> reader;
  vtkNew<jitter_testing::MessageObserver> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->Update();
  ASSERT_FALSE(messages->Errors.empty());
  EXPECT_NE(messages->Errors[0].find("No FileName set"), std::string::npos);
  messages->Errors.clear();
  // A folder is read as frames, one pose per file: one without any says so.
  const TemporaryFolder empty;
  reader->SetFileName(empty.File("").c_str());
  reader->Update();
  ASSERT_FALSE(messages->Errors.empty());
  EXPECT_NE(messages->Errors[0].find(empty.File("") + ": no frames"), std::string::npos)
    << messages->Errors[0];
}

// Three frames as Kinect's exporter leaves them, one pose per file.
void WriteFrames(const TemporaryFolder& folder)
{
  const char* states[3][2] = { { "Tracked", "Inferred" }, { "Tracked", "NotTracked" },
    { "Inferred", "Tracked" } };
  for (int i = 0; i < 3; ++i)
  {
    std::ofstream(folder.File("frame_" + std::to_string(i) + ".json"))
      << "{\"FrameID\": " << i << ", \"Bodies\": [{\"Joints\": [{\"JointType\": \"Head\", "
      << "\"TrackingState\": \"" << states[i][0] << "\", \"Position\": {\"X\": " << i
      << ", \"Y\": 1, \"Z\": 2}}, {\"JointType\": \"Neck\", \"TrackingState\": \"" << states[i][1]
      << "\", \"Position\": {\"X\": 5, \"Y\": 6, \"Z\": 7}}]}], "
      << "\"Timestamp\": " << 0.5 * i << "}";
  }
}

TEST(JointSequenceReader, ANumberedSeriesOfFramesIsOneRecordingWithItsTrackingStates)
{
  const TemporaryFolder folder;
  WriteFrames(folder);
  vtkNew<vtkJointSequenceReader> reader;
  // As ParaView gives a series opened as one: every file, in the dialog's order.
  for (const char* name : { "frame_2.json", "frame_0.json", "frame_1.json" })
  {
    reader->AddFileName(folder.File(name).c_str());
  }
  EXPECT_EQ(reader->GetNumberOfFileNames(), 3);
  reader->UpdateInformation();
  EXPECT_EQ(reader->GetNumberOfPoses(), 3);
  reader->UpdateTimeStep(0.5);
  vtkPolyData* output = reader->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), 2);
  vtkDataArray* states = output->GetPointData()->GetArray("TrackingState");
  ASSERT_NE(states, nullptr);
  EXPECT_EQ(states->GetTuple1(0), 2.0); // Tracked
  EXPECT_EQ(states->GetTuple1(1), 0.0); // NotTracked
  EXPECT_EQ(output->GetPoint(1)[0], 5.0);
  // Asked for, a NotTracked sample is a missing one.
  reader->TreatNotTrackedAsMissingOn();
  reader->UpdateTimeStep(0.5);
  EXPECT_TRUE(std::isnan(reader->GetOutput()->GetPoint(1)[0]));
  EXPECT_EQ(reader->GetOutput()->GetPoint(0)[0], 1.0);
  // The folder itself gives the same recording; setting a file name forgets the others.
  reader->SetFileName(folder.File("").c_str());
  EXPECT_EQ(reader->GetNumberOfFileNames(), 1);
  reader->TreatNotTrackedAsMissingOff();
  reader->UpdateTimeStep(1.0);
  EXPECT_EQ(reader->GetNumberOfPoses(), 3);
  EXPECT_EQ(reader->GetOutput()->GetPointData()->GetArray("TrackingState")->GetTuple1(0), 1.0);

  // Through the filter, each step keeps its own states (the recording is then taken step by
  // step: the states differ from step to step).
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  for (const double t : { 0.0, 0.5, 1.0 })
  {
    filter->UpdateTimeStep(t);
    vtkDataArray* passed = filter->GetOutput()->GetPointData()->GetArray("TrackingState");
    ASSERT_NE(passed, nullptr);
    EXPECT_EQ(passed->GetTuple1(1), t == 0.0 ? 1.0 : (t == 0.5 ? 0.0 : 2.0)) << t;
  }

  // Written as JSON or as frames through the pipeline, the states come along.
  for (const std::string& target : { folder.File("out.json"), folder.File("out/") })
  {
    vtkNew<vtkJointSequenceWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(target.c_str());
    writer->Write();
    const jitter::JointTable back = jitter::ReadJointTableFile(target);
    EXPECT_EQ(
      back.TrackingStates, (std::vector<jitter::TrackingState>{ jitter::TrackingState::Tracked,
                             jitter::TrackingState::Inferred, jitter::TrackingState::Tracked,
                             jitter::TrackingState::NotTracked, jitter::TrackingState::Inferred,
                             jitter::TrackingState::Tracked }))
      << target;
  }
}

std::string SampleFile(const std::string& name)
{
  return std::string(JITTER_DATA_DIR) + "/" + name;
}

TEST(JointSequenceReader, KinectNamesGetSkeletonLinesThatPassThroughTheFilter)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(SampleFile("sample_recording.tsv").c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->UpdateTimeStep(1.0);
  vtkPolyData* read = reader->GetOutput();
  // Head-Neck, Neck-SpineBase, and both hands and the foot to SpineBase (their own
  // ancestors are not in the file).
  EXPECT_EQ(read->GetNumberOfLines(), 5);
  EXPECT_EQ(read->GetNumberOfVerts(), 6);
  vtkPolyData* corrected = filter->GetOutput();
  ASSERT_EQ(corrected->GetNumberOfLines(), 5);
  vtkIdType n = 0;
  const vtkIdType* ends = nullptr;
  corrected->GetLines()->InitTraversal();
  ASSERT_TRUE(corrected->GetLines()->GetNextCell(n, ends));
  EXPECT_EQ(n, 2);
  EXPECT_EQ(ends[0], 1); // Neck
  EXPECT_EQ(ends[1], 0); // Head

  reader->ConnectSkeletonOff();
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfLines(), 0);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfVerts(), 6);
}

TEST(JointSequenceReader, OtherNamesGetVerticesOnly)
{
  TemporaryFolder folder;
  const std::string path = folder.File("markers.tsv");
  jitter_testing::WriteFileBytes(
    path, "Timestamp\tLASI_X\tLASI_Y\tLASI_Z\tRASI_X\tRASI_Y\tRASI_Z\n0\t1\t2\t3\t4\t5\t6\n");
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfLines(), 0);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfVerts(), 2);
}

TEST(JointSequenceReader, ReadsQualisysAndTrcWithTheirUnits)
{
  for (const char* name : { "sample_recording_qtm.tsv", "sample_recording.trc" })
  {
    vtkNew<vtkJointSequenceReader> reader;
    EXPECT_EQ(reader->CanReadFile(SampleFile(name).c_str()), 1) << name;
    reader->SetFileName(SampleFile(name).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetNumberOfPoses(), 300) << name;
    EXPECT_EQ(reader->GetNumberOfJoints(), 6) << name;
    auto* unit = vtkStringArray::SafeDownCast(
      reader->GetOutput()->GetFieldData()->GetAbstractArray("LengthUnit"));
    ASSERT_NE(unit, nullptr);
    EXPECT_EQ(unit->GetValue(0), "mm") << name;
  }
}

TEST(JointSequenceReader, HeaderCountsThatDisagreeAreAWarning)
{
  TemporaryFolder folder;
  const std::string path = folder.File("short.tsv");
  jitter_testing::WriteFileBytes(
    path, "NO_OF_FRAMES\t5\nFREQUENCY\t100\nMARKER_NAMES\tA\n1\t2\t3\n4\t5\t6\n");
  vtkNew<vtkJointSequenceReader> reader;
  vtkNew<jitter_testing::MessageObserver> messages;
  reader->AddObserver(vtkCommand::WarningEvent, messages);
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  ASSERT_EQ(messages->Warnings.size(), 1u);
  EXPECT_NE(messages->Warnings[0].find("NO_OF_FRAMES says 5 but the file has 2 data rows"),
    std::string::npos);
  EXPECT_EQ(reader->GetNumberOfPoses(), 2);
}

// Reads every time step of a file through the reader.
struct Recording
{
  std::vector<double> Times;
  std::vector<double> Positions;
  std::vector<std::string> Names;
  std::string Unit;
};

Recording ReadAll(const std::string& path)
{
  Recording r;
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  for (int i = 0; i < n; ++i)
  {
    reader->UpdateTimeStep(steps[i]);
    vtkPolyData* output = reader->GetOutput();
    r.Times.push_back(steps[i]);
    for (vtkIdType j = 0; j < output->GetNumberOfPoints(); ++j)
    {
      double xyz[3];
      output->GetPoint(j, xyz);
      r.Positions.insert(r.Positions.end(), xyz, xyz + 3);
      if (i == 0)
      {
        r.Names.push_back(
          vtkStringArray::SafeDownCast(output->GetPointData()->GetAbstractArray("JointName"))
            ->GetValue(j));
      }
    }
    r.Unit = vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("LengthUnit"))
               ->GetValue(0);
  }
  return r;
}

void ExpectIdentical(const Recording& a, const Recording& b)
{
  EXPECT_EQ(a.Names, b.Names);
  EXPECT_EQ(a.Unit, b.Unit);
  ASSERT_EQ(a.Times.size(), b.Times.size());
  ASSERT_EQ(a.Positions.size(), b.Positions.size());
  EXPECT_EQ(0, std::memcmp(a.Times.data(), b.Times.data(), a.Times.size() * sizeof(double)));
  EXPECT_EQ(
    0, std::memcmp(a.Positions.data(), b.Positions.data(), a.Positions.size() * sizeof(double)));
}

TEST(JointSequenceWriter, RoundTripIsBitForBit)
{
  TemporaryFolder folder;
  const Recording original = ReadAll(GoldenInput());
  for (const char* name : { "copy.tsv", "copy.csv" })
  {
    vtkNew<vtkJointSequenceReader> reader;
    reader->SetFileName(GoldenInput().c_str());
    vtkNew<vtkJointSequenceWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(folder.File(name).c_str());
    ASSERT_EQ(writer->Write(), 1);
    ExpectIdentical(ReadAll(folder.File(name)), original);
  }
  EXPECT_NE(jitter_testing::ReadFileBytes(folder.File("copy.csv")).find("Timestamp,Head_X,"),
    std::string::npos);
}

TEST(JointSequenceWriter, WritesTheCorrectedRecordingAndKeepsTheUnit)
{
  TemporaryFolder folder;
  const std::string input = folder.File("cm.tsv");
  jitter_testing::WriteFileBytes(input,
    "LengthUnit\tcm\nTimestamp\tA_X\tA_Y\tA_Z\n0\t0\t0\t0\n1\t500\t0\t0\n2\t0\t0\t0\n3\t0\t0\t0\n");
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(input.c_str());
  reader->SetTimeUnit(vtkJointSequenceReader::SECONDS); // a step of 1 would be ms for Auto
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(folder.File("out.tsv").c_str());
  ASSERT_EQ(writer->Write(), 1);
  // 5 m in 1 s is a twitch: pose 1 is interpolated back to 0. The unit line is kept, and
  // the correction is recorded after it.
  EXPECT_EQ(jitter_testing::ReadFileBytes(folder.File("out.tsv")),
    "LengthUnit\tcm\n"
    "processing_steps\t[{'processing_type': 'correct_jitter', 'velocity_threshold': 1.0, "
    "'window': 5, 'window_unit': 'poses', 'method': 'default', 'correct_twitches': True, "
    "'correct_jumps': True}]\n"
    "Timestamp\tA_X\tA_Y\tA_Z\n0\t0\t0\t0\n1\t0\t0\t0\n2\t0\t0\t0\n3\t0\t0\t0\n");
}

TEST(JointSequenceIO, TimestampsInTheFilesUnitAreSecondsInsideAndWrittenBackAsTheyWere)
{
  TemporaryFolder folder;
  const std::string input = folder.File("ms.tsv");
  const std::string text = "Timestamp\tA_X\tA_Y\tA_Z\n0\t0\t0\t0\n33\t0\t0\t0\n67\t0\t0\t0\n"
                           "100\t0\t0\t0\n1001\t0\t0\t0\n";
  jitter_testing::WriteFileBytes(input, text);
  for (const int unit : { vtkJointSequenceReader::AUTO, vtkJointSequenceReader::SECONDS,
         vtkJointSequenceReader::HUNDRED_NANOSECONDS })
  {
    vtkNew<vtkJointSequenceReader> reader;
    reader->SetFileName(input.c_str());
    reader->SetTimeUnit(unit);
    reader->UpdateInformation();
    vtkInformation* info = reader->GetOutputInformation(0);
    ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 5);
    const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double perSecond = unit == vtkJointSequenceReader::AUTO      ? 1e3
                             : unit == vtkJointSequenceReader::SECONDS ? 1.0
                                                                       : 1e7;
    EXPECT_EQ(steps[2], 67.0 / perSecond) << unit;
    EXPECT_EQ(steps[4], 1001.0 / perSecond) << unit;
    reader->Update();
    auto* name = vtkStringArray::SafeDownCast(
      reader->GetOutput()->GetFieldData()->GetAbstractArray("TimeUnit"));
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(name->GetValue(0), unit == vtkJointSequenceReader::AUTO      ? "ms"
                                 : unit == vtkJointSequenceReader::SECONDS ? "s"
                                                                           : "100ns");
    // Through the writer, the timestamps go back in the file's unit.
    vtkNew<vtkJointSequenceWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(folder.File("out.tsv").c_str());
    ASSERT_EQ(writer->Write(), 1);
    EXPECT_EQ(jitter_testing::ReadFileBytes(folder.File("out.tsv")), text) << unit;
  }
}

TEST(JointSequenceWriter, FailureLeavesNoFileAndKeepsAnExistingOne)
{
  TemporaryFolder folder;
  vtkNew<jitter_testing::CountingJointSource> source;
  source->Joints = 2;
  source->Times = { 0, 1, 2 };
  source->Positions.assign(3 * 2 * 3, 0.5);
  source->DropPointAtStep = 2; // the writer cannot make a table of this

  const std::string existing = folder.File("precious.tsv");
  jitter_testing::WriteFileBytes(existing, "the only copy\n");
  vtkNew<vtkJointSequenceWriter> writer;
  vtkNew<jitter_testing::MessageObserver> messages;
  writer->AddObserver(vtkCommand::ErrorEvent, messages);
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(existing.c_str());
  EXPECT_EQ(writer->Write(), 0);
  ASSERT_FALSE(messages->Errors.empty());
  EXPECT_NE(messages->Errors[0].find("the number of points changes from 2 to 1 at time step 2"),
    std::string::npos)
    << messages->Errors[0];
  EXPECT_EQ(jitter_testing::ReadFileBytes(existing), "the only copy\n");

  messages->Errors.clear();
  source->DropPointAtStep = static_cast<std::size_t>(-1);
  const std::string unwritable = folder.File("missing-folder/out.tsv");
  writer->SetFileName(unwritable.c_str());
  EXPECT_EQ(writer->Write(), 0);
  ASSERT_FALSE(messages->Errors.empty());
  EXPECT_NE(messages->Errors[0].find(unwritable + ": cannot create"), std::string::npos)
    << messages->Errors[0];
  EXPECT_FALSE(Exists(unwritable));

  // And it works once the input is good and the folder exists: nothing else is left there.
  writer->SetFileName(existing.c_str());
  EXPECT_EQ(writer->Write(), 1);
  EXPECT_EQ(jitter_testing::ReadFileBytes(existing).rfind("Timestamp\tJoint0_X", 0), 0u);
}

} // namespace

using jitter_testing::ExecutionCounter;

TEST(JointSequenceIO, TheWholeRecordingPassesInOneExecution)
{
  // The reader gives every pose with the first, the filter takes them at once and hands
  // the corrected recording on whole: writing 400 poses runs the reader and the filter
  // once each, and the table is the one written pose by pose.
  TemporaryFolder folder;
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(GoldenInput().c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(folder.File("whole.tsv").c_str());
  vtkNew<ExecutionCounter> readerRuns;
  vtkNew<ExecutionCounter> filterRuns;
  reader->AddObserver(vtkCommand::StartEvent, readerRuns);
  filter->AddObserver(vtkCommand::StartEvent, filterRuns);
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(readerRuns->Count, 1);
  EXPECT_EQ(filterRuns->Count, 1);

  // The same correction from a source that gives one pose per execution.
  const Recording input = ReadAll(GoldenInput());
  auto posePerExecution = [&input]
  {
    auto s = vtkSmartPointer<jitter_testing::CountingJointSource>::New();
    s->Joints = input.Names.size();
    s->Times = input.Times;
    s->Positions = input.Positions;
    return s;
  };
  const auto source = posePerExecution();
  vtkNew<vtkJitterCorrectionFilter> stepwise;
  stepwise->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkJointSequenceWriter> stepwiseWriter;
  stepwiseWriter->SetInputConnection(stepwise->GetOutputPort());
  stepwiseWriter->SetFileName(folder.File("stepwise.tsv").c_str());
  ASSERT_EQ(stepwiseWriter->Write(), 1);
  EXPECT_EQ(source->Executions, 400);
  const Recording whole = ReadAll(folder.File("whole.tsv"));
  const Recording steps = ReadAll(folder.File("stepwise.tsv"));
  ASSERT_EQ(whole.Positions.size(), steps.Positions.size());
  EXPECT_EQ(
    0, std::memcmp(whole.Positions.data(), steps.Positions.data(), whole.Positions.size() * 8));

  // A writer fed one pose per execution writes the same table as one fed whole.
  const auto raw = posePerExecution();
  vtkNew<vtkJointSequenceWriter> rawWriter;
  rawWriter->SetInputConnection(raw->GetOutputPort());
  rawWriter->SetFileName(folder.File("raw.tsv").c_str());
  ASSERT_EQ(rawWriter->Write(), 1);
  EXPECT_EQ(raw->Executions, 400);
  EXPECT_EQ(ReadAll(folder.File("raw.tsv")).Positions, input.Positions);
}

TEST(JointSequenceIO, PropertyChangesOnAWholeRecordingStartFromTheInput)
{
  // A recording taken whole keeps no undo log: a new correction puts the changed samples
  // back from the reader's array. Changing the properties back and forth (holds included)
  // gives what a new pipeline gives each time, never reads the file again and never
  // touches the reader's data.
  struct Settings
  {
    int Method;
    double Threshold;
    double Window;
  };
  const Settings sequence[] = { { vtkJitterCorrectionFilter::DEFAULT, 1.0, 5 },
    { vtkJitterCorrectionFilter::CUBIC, 1.0, 5 }, { vtkJitterCorrectionFilter::AKIMA, 0.5, 1 },
    { vtkJitterCorrectionFilter::PCHIP, 0.5, 8 }, { vtkJitterCorrectionFilter::DEFAULT, 1.0, 1 },
    { vtkJitterCorrectionFilter::DEFAULT, 1.0, 5 } };
  auto apply = [](vtkJitterCorrectionFilter* filter, const Settings& settings)
  {
    filter->SetInterpolationMethod(settings.Method);
    filter->SetVelocityThreshold(settings.Threshold);
    filter->SetWindow(settings.Window);
  };
  TemporaryFolder folder;
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(GoldenInput().c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  vtkNew<ExecutionCounter> readerRuns;
  reader->AddObserver(vtkCommand::StartEvent, readerRuns);
  int run = 0;
  for (const Settings& settings : sequence)
  {
    const std::string name = "run" + std::to_string(run++);
    apply(filter, settings);
    writer->SetFileName(folder.File(name + ".tsv").c_str());
    ASSERT_EQ(writer->Write(), 1) << name;

    vtkNew<vtkJointSequenceReader> freshReader;
    freshReader->SetFileName(GoldenInput().c_str());
    vtkNew<vtkJitterCorrectionFilter> fresh;
    fresh->SetInputConnection(freshReader->GetOutputPort());
    apply(fresh, settings);
    vtkNew<vtkJointSequenceWriter> freshWriter;
    freshWriter->SetInputConnection(fresh->GetOutputPort());
    freshWriter->SetFileName(folder.File(name + "-fresh.tsv").c_str());
    ASSERT_EQ(freshWriter->Write(), 1) << name;
    EXPECT_EQ(jitter_testing::ReadFileBytes(folder.File(name + ".tsv")),
      jitter_testing::ReadFileBytes(folder.File(name + "-fresh.tsv")))
      << name << ": method " << settings.Method << ", threshold " << settings.Threshold
      << ", window " << settings.Window;
  }
  EXPECT_EQ(readerRuns->Count, 1);
  EXPECT_NE(jitter_testing::ReadFileBytes(folder.File("run0.tsv")),
    jitter_testing::ReadFileBytes(folder.File("run1.tsv")));
  EXPECT_NE(jitter_testing::ReadFileBytes(folder.File("run0.tsv")),
    jitter_testing::ReadFileBytes(folder.File("run4.tsv")));

  // The reader's own output is still the file's recording at every pose.
  const Recording input = ReadAll(GoldenInput());
  const std::size_t width = input.Names.size() * 3;
  for (std::size_t p = 0; p < input.Times.size(); ++p)
  {
    reader->UpdateTimeStep(input.Times[p]);
    vtkDataArray* points = reader->GetOutput()->GetPoints()->GetData();
    for (std::size_t i = 0; i < width; ++i)
    {
      ASSERT_EQ(points->GetComponent(static_cast<vtkIdType>(i / 3), static_cast<int>(i % 3)),
        input.Positions[p * width + i])
        << "pose " << p;
    }
  }
}

namespace
{
// Every step's corrected points of `filter`, and its corrected-points total.
std::vector<double> CorrectedSteps(
  vtkJitterCorrectionFilter* filter, const double* times, int steps)
{
  std::vector<double> all;
  for (int s = 0; s < steps; ++s)
  {
    filter->UpdateTimeStep(times[s]);
    vtkPoints* points = filter->GetOutput()->GetPoints();
    for (vtkIdType p = 0; points && p < points->GetNumberOfPoints(); ++p)
    {
      const double* xyz = points->GetPoint(p);
      all.insert(all.end(), xyz, xyz + 3);
    }
  }
  return all;
}
} // namespace

// Handed over (jitter-correct's pipeline), the recording is the filter's: it corrects it
// where it is, with the same result as from a copy beside the reader's. The reader keeps
// nothing of it: a second consumer takes the steps one by one, the reader reading the file
// once more for them, and a file changed since it was opened is refused, not mixed in.
TEST(JointSequenceReader, AHandedOverRecordingIsCorrectedWhereItIsAndReadAgainWhenAsked)
{
  const TemporaryFolder folder;
  const std::string path = folder.File("take.tsv");
  jitter_testing::WriteFileBytes(path, jitter_testing::ReadFileBytes(GoldenInput()));

  vtkNew<vtkJointSequenceReader> kept;
  kept->SetFileName(path.c_str());
  vtkNew<vtkJitterCorrectionFilter> fromCopy;
  fromCopy->SetInputConnection(kept->GetOutputPort());
  kept->UpdateInformation();
  vtkInformation* info = kept->GetOutputInformation(0);
  const int steps = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const std::vector<double> times(info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) + steps);
  const std::vector<double> expected = CorrectedSteps(fromCopy, times.data(), steps);
  ASSERT_EQ(expected.size(), static_cast<std::size_t>(steps) * 5 * 3);
  fromCopy->SetVelocityThreshold(0.5);
  const std::vector<double> expectedAtHalf = CorrectedSteps(fromCopy, times.data(), steps);
  ASSERT_NE(expectedAtHalf, expected);

  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(path.c_str());
  reader->HandOverRecordingOn();
  vtkNew<jitter_testing::ExecutionCounter> executions;
  reader->AddObserver(vtkCommand::StartEvent, executions);
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  EXPECT_EQ(CorrectedSteps(filter, times.data(), steps), expected);
  EXPECT_EQ(executions->Count, 1);
  // Taken: the reader's output no longer carries it.
  EXPECT_FALSE(reader->GetOutput()->GetInformation()->Has(vtkJointRecordingKeys::POSITIONS()));
  // Corrected in place without an undo log, its originals are nowhere: a property change
  // takes the recording again, the reader reading its file once more (and keeping it).
  filter->SetVelocityThreshold(0.5);
  EXPECT_EQ(CorrectedSteps(filter, times.data(), steps), expectedAtHalf);
  EXPECT_EQ(executions->Count, 2);
  filter->SetVelocityThreshold(1.0);
  EXPECT_EQ(CorrectedSteps(filter, times.data(), steps), expected);
  EXPECT_EQ(executions->Count, 2); // a kept copy now, put back from the undo log

  vtkNew<vtkJitterCorrectionFilter> second;
  second->SetInputConnection(reader->GetOutputPort());
  EXPECT_EQ(CorrectedSteps(second, times.data(), steps), expected);
  EXPECT_EQ(executions->Count, 3); // the first step, which carries the whole recording

  // Shown beside the input positions, the originals are kept: no reading again.
  vtkNew<vtkJointSequenceReader> showing;
  showing->SetFileName(path.c_str());
  showing->HandOverRecordingOn();
  vtkNew<jitter_testing::ExecutionCounter> reads;
  showing->AddObserver(vtkCommand::StartEvent, reads);
  vtkNew<vtkJitterCorrectionFilter> beside;
  beside->SetInputConnection(showing->GetOutputPort());
  beside->KeepInputPositionsOn();
  EXPECT_EQ(CorrectedSteps(beside, times.data(), steps), expected);
  beside->UpdateTimeStep(times[5]);
  auto* input =
    vtkDataArray::SafeDownCast(beside->GetOutput()->GetPointData()->GetArray("InputPosition"));
  ASSERT_NE(input, nullptr);
  kept->UpdateTimeStep(times[5]);
  EXPECT_EQ(input->GetTuple3(0)[1], kept->GetOutput()->GetPoint(0)[1]);
  beside->SetVelocityThreshold(0.5);
  EXPECT_EQ(CorrectedSteps(beside, times.data(), steps), expectedAtHalf);
  EXPECT_EQ(reads->Count, 1);

  // Handed over again by a new reader; then the file changes before it is asked again.
  vtkNew<vtkJointSequenceReader> another;
  another->SetFileName(path.c_str());
  another->HandOverRecordingOn();
  vtkNew<vtkJitterCorrectionFilter> third;
  third->SetInputConnection(another->GetOutputPort());
  third->UpdateTimeStep(times[0]);
  std::string text = jitter_testing::ReadFileBytes(path);
  text.insert(text.find('\n', text.find("Timestamp")) + 1,
    "-1\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\n");
  jitter_testing::WriteFileBytes(path, text);
  vtkNew<jitter_testing::MessageObserver> messages;
  another->AddObserver(vtkCommand::ErrorEvent, messages);
  another->UpdateTimeStep(times[7]);
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(messages->Errors[0].find(path + ": the file has changed since it was opened"),
    std::string::npos)
    << messages->Errors[0];
  EXPECT_EQ(another->GetOutput()->GetNumberOfPoints(), 0);
}
