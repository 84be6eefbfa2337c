// SPDX-License-Identifier: BSD-3-Clause
// Progress and stopping: the reader, the filter and the writer report how far they are,
// with a text naming the stage, and stop when an observer of that progress asks them to
// (as ParaView's abort does, through the abort flag): empty outputs, no message, no file
// written or clobbered, nothing kept half done; the next update works as if nothing
// happened. Also the before-and-after array (KeepInputPositions).
#include "FormatRegistry.h"
#include "PipelineTestUtilities.h"
#include "SmpThreads.h"
#include "TemporaryFolder.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{

using jitter_testing::CountingJointSource;
using jitter_testing::ExecutionCounter;
using jitter_testing::MessageObserver;
using jitter_testing::TemporaryFolder;

// Twenty joints moving smoothly, each with a twitch every 97 poses: tens of megabytes of
// text, so that the reader reports progress many times.
jitter::JointTable MakeRecording(std::size_t poses, std::size_t joints)
{
  jitter::JointTable table;
  for (std::size_t j = 0; j < joints; ++j)
  {
    table.JointNames.push_back("Joint" + std::to_string(j));
  }
  table.Times.resize(poses);
  table.Positions.resize(poses * joints * 3);
  for (std::size_t p = 0; p < poses; ++p)
  {
    table.Times[p] = static_cast<double>(p) / 120.0;
    for (std::size_t j = 0; j < joints; ++j)
    {
      double* xyz = table.Positions.data() + (p * joints + j) * 3;
      const double t = table.Times[p] + 0.1 * static_cast<double>(j);
      xyz[0] = 0.3 * std::sin(t);
      xyz[1] = 1.0 + 0.2 * std::cos(1.3 * t);
      xyz[2] = 0.01 * static_cast<double>(j);
      if ((p + 7 * j) % 97 == 50)
      {
        xyz[0] += 0.5; // a twitch of one pose, at 60 m/s
      }
    }
  }
  return table;
}

std::string Contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// What an algorithm reports: each progress value with its text, in order; and, once the
// progress of a stage whose text starts with StopIn reaches StopAt, a request to stop.
class ProgressRecorder : public vtkCommand
{
public:
  static ProgressRecorder* New() { return new ProgressRecorder; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    // VTK's events come from the thread that updates the pipeline, whatever threads work.
    this->OtherThreads += std::this_thread::get_id() == this->Thread ? 0 : 1;
    auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
    const double value = *static_cast<double*>(data);
    const char* text = algorithm->GetProgressText();
    this->Values.push_back(value);
    this->Texts.emplace_back(text ? text : "");
    if (!this->StopIn.empty() && !this->Stopped && this->Texts.back().rfind(this->StopIn, 0) == 0 &&
        value >= this->StopAt)
    {
      this->Stopped = true;
      this->StopValue = value;
      this->StopIndex = this->Values.size() - 1;
      algorithm->SetAbortExecute(1);
    }
  }
  // The values reported while the text was `text`.
  std::vector<double> ValuesOf(const std::string& text) const
  {
    std::vector<double> values;
    for (std::size_t i = 0; i < this->Values.size(); ++i)
    {
      if (this->Texts[i] == text)
      {
        values.push_back(this->Values[i]);
      }
    }
    return values;
  }
  std::vector<double> Values;
  std::vector<std::string> Texts;
  std::thread::id Thread = std::this_thread::get_id(); // the test's, which updates
  int OtherThreads = 0;                                // reports from any other thread
  std::string StopIn;
  double StopAt = 0.5;
  bool Stopped = false;
  double StopValue = -1.0;
  std::size_t StopIndex = 0;
};

// The algorithm's own reports among `reported`: without the executive's 0 and 1 at the
// start and end of each execution.
std::vector<double> OwnReports(const std::vector<double>& reported)
{
  std::vector<double> own;
  for (double value : reported)
  {
    if (value > 0.0 && value < 1.0)
    {
      own.push_back(value);
    }
  }
  return own;
}

void ExpectRisingWithin(const std::vector<double>& reported, double from, double to)
{
  const std::vector<double> values = OwnReports(reported);
  ASSERT_GE(values.size(), 3U);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    EXPECT_GE(values[i], from);
    EXPECT_LE(values[i], to);
    if (i > 0)
    {
      EXPECT_GE(values[i], values[i - 1]) << "at report " << i;
    }
  }
}

class ProgressAndStop : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Folder = new TemporaryFolder;
    Recording = Folder->File("long.tsv");
    jitter::WriteJointTableFile(Recording, MakeRecording(24000, 20));
  }
  static void TearDownTestSuite()
  {
    delete Folder;
    Folder = nullptr;
  }
  static TemporaryFolder* Folder;
  static std::string Recording;
};
TemporaryFolder* ProgressAndStop::Folder = nullptr;
std::string ProgressAndStop::Recording;

TEST_F(ProgressAndStop, TheReaderReportsItsProgressByBytesUnderTheFileName)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(Recording.c_str());
  vtkNew<ProgressRecorder> progress;
  reader->AddObserver(vtkCommand::ProgressEvent, progress);
  reader->UpdateInformation();
  const std::vector<double> reading = progress->ValuesOf("Reading long.tsv");
  ExpectRisingWithin(reading, 0.0, 1.0);
  EXPECT_GT(reading.back(), 0.8); // the file is about 40 MB, reported by the megabyte or more
  EXPECT_LT(reading.front(), 0.2);
  EXPECT_EQ(reader->GetNumberOfPoses(), 24000);
}

TEST_F(ProgressAndStop, AStoppedReadGivesAnEmptyOutputAndTheNextUpdateReadsTheFile)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(Recording.c_str());
  vtkNew<ProgressRecorder> progress;
  progress->StopIn = "Reading";
  reader->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<MessageObserver> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->AddObserver(vtkCommand::WarningEvent, messages);
  reader->Update();
  ASSERT_TRUE(progress->Stopped);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetNumberOfPoses(), 0);
  EXPECT_FALSE(
    reader->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(messages->Warnings.empty());

  // No property changed: the stopped read alone makes the reader out of date.
  reader->Update();
  EXPECT_EQ(reader->GetNumberOfPoses(), 24000);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 20);
  EXPECT_EQ(
    reader->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 24000);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST_F(ProgressAndStop, AC3dReadIsReportedAndStoppedToo)
{
  TemporaryFolder folder;
  const std::string c3d = folder.File("long.c3d");
  jitter::WriteJointTableFile(c3d, MakeRecording(3000, 20));
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(c3d.c_str());
  vtkNew<ProgressRecorder> progress;
  progress->StopIn = "Reading long.c3d";
  progress->StopAt = 0.0; // at its first report
  reader->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<MessageObserver> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->Update();
  ASSERT_TRUE(progress->Stopped);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  reader->Update();
  EXPECT_EQ(reader->GetNumberOfPoses(), 3000);
  EXPECT_EQ(progress->ValuesOf("Reading long.c3d").back(), 1.0);
}

// Totals and one corrected pose of a filter that ran to the end, to compare with.
struct Result
{
  vtkIdType Twitches = -1;
  vtkIdType Jumps = -1;
  vtkIdType Rows = -1;
  std::vector<double> Pose; // coordinates of pose `PoseAt`
};
constexpr double PoseAt = 150.0 / 120.0;

Result ResultOf(vtkJitterCorrectionFilter* filter)
{
  filter->UpdateTimeStep(PoseAt);
  Result r;
  vtkPolyData* output = filter->GetOutput();
  auto count = [&](const char* name)
  {
    auto* array = vtkIdTypeArray::SafeDownCast(output->GetFieldData()->GetArray(name));
    return array ? array->GetValue(0) : -1;
  };
  r.Twitches = count("NumberOfTwitches");
  r.Jumps = count("NumberOfJumps");
  r.Rows = vtkTable::SafeDownCast(filter->GetOutputDataObject(1))->GetNumberOfRows();
  for (vtkIdType p = 0; p < output->GetNumberOfPoints(); ++p)
  {
    double xyz[3];
    output->GetPoint(p, xyz);
    r.Pose.insert(r.Pose.end(), xyz, xyz + 3);
  }
  return r;
}

Result Uninterrupted(const std::string& file)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  return ResultOf(filter);
}

void ExpectSame(const Result& a, const Result& b)
{
  EXPECT_EQ(a.Twitches, b.Twitches);
  EXPECT_EQ(a.Jumps, b.Jumps);
  EXPECT_EQ(a.Rows, b.Rows);
  EXPECT_EQ(a.Pose, b.Pose);
}

// STDThread on two threads, and a filter of the recording read.
vtkSmartPointer<vtkJitterCorrectionFilter> OnTwoThreads(const std::string& recording)
{
  EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
  vtkSMPTools::Initialize(2);
  vtkNew<vtkJointSequenceReader> reader; // kept by the filter's input
  reader->SetFileName(recording.c_str());
  auto filter = vtkSmartPointer<vtkJitterCorrectionFilter>::New();
  filter->SetInputConnection(reader->GetOutputPort());
  return filter;
}

// A threshold change whose correction an observer stops at its first report, made by
// `update`: stopped at once (below `stopBelow`, nothing reported after the stop but the
// executive's own end, every report from the updating thread), then the whole correction
// again once the observer is gone.
void ExpectAStopAtOnceThenTheWholeAgain(vtkJitterCorrectionFilter* filter, const Result& expected,
  const std::function<void()>& update, double stopBelow)
{
  filter->SetVelocityThreshold(filter->GetVelocityThreshold() * 0.9);
  vtkNew<ProgressRecorder> stopping;
  stopping->StopIn = "Correcting";
  stopping->StopAt = 1e-9; // the first report after the start
  filter->AddObserver(vtkCommand::ProgressEvent, stopping);
  update();
  EXPECT_TRUE(stopping->Stopped);
  EXPECT_EQ(stopping->OtherThreads, 0);
  EXPECT_LT(stopping->StopValue, stopBelow);
  ASSERT_EQ(stopping->Values.size(), stopping->StopIndex + 2);
  EXPECT_EQ(stopping->Values.back(), 1.0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  filter->RemoveAllObservers();
  filter->SetVelocityThreshold(filter->GetVelocityThreshold() / 0.9);
  ExpectSame(ResultOf(filter), expected);
}

// The correction reports and stops by poses from the blocks the calling thread runs: all of
// them with the sequential backend, which these tests use whatever the VTK build's default
// (a build whose default runs blocks on other threads reports the start and the end, and
// stops once the blocks return).
class SequentialBackend
{
public:
  SequentialBackend()
    : Was(vtkSMPTools::GetBackend())
  {
    vtkSMPTools::SetBackend("Sequential");
  }
  ~SequentialBackend() { vtkSMPTools::SetBackend(this->Was.c_str()); }
  SequentialBackend(const SequentialBackend&) = delete;
  SequentialBackend& operator=(const SequentialBackend&) = delete;

private:
  std::string Was;
};

TEST_F(ProgressAndStop, TheFilterReportsCorrectingByPoses)
{
  const SequentialBackend sequential;
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(Recording.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<ProgressRecorder> progress;
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  const Result r = ResultOf(filter);
  ExpectRisingWithin(progress->ValuesOf("Correcting jitter"), 0.0, 1.0);
  EXPECT_EQ(progress->ValuesOf("Correcting jitter").back(), 1.0);
  // Handed over whole by the reader: nothing to take in step by step.
  EXPECT_TRUE(progress->ValuesOf("Taking the recording in").empty());
  EXPECT_GT(r.Twitches, 4000); // about 20 x 24000 / 97
}

TEST_F(ProgressAndStop, AStoppedCorrectionLeavesEmptyOutputsAndTheKeptInputWhole)
{
  const SequentialBackend sequential;
  const Result expected = Uninterrupted(Recording);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(Recording.c_str());
  vtkNew<ExecutionCounter> reads;
  reader->AddObserver(vtkCommand::StartEvent, reads);
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  vtkNew<ProgressRecorder> progress;
  progress->StopIn = "Correcting";
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<MessageObserver> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->AddObserver(vtkCommand::WarningEvent, messages);

  vtkNew<ExecutionCounter> runs;
  filter->AddObserver(vtkCommand::StartEvent, runs);
  filter->UpdateTimeStep(PoseAt);
  ASSERT_TRUE(progress->Stopped);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(1))->GetNumberOfColumns(), 0);
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(2))->GetNumberOfColumns(), 0);
  EXPECT_EQ(filter->GetNumberOfCorrections(), 0);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(messages->Warnings.empty());
  // Stopped at once: nothing reported after the stop but the executive's own end.
  EXPECT_GE(progress->StopValue, 0.5);
  EXPECT_LT(progress->StopValue, 0.8);
  ASSERT_EQ(progress->Values.size(), progress->StopIndex + 2);
  EXPECT_EQ(progress->Values.back(), 1.0);
  EXPECT_EQ(filter->GetAbortExecute(), 0); // the request taken
  EXPECT_EQ(runs->Count, 1);
  // The tables asked for next, as ParaView asks for each port of an update in turn: the
  // stop stands.
  filter->GetExecutive()->Update(1);
  filter->GetExecutive()->Update(2);
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(1))->GetNumberOfColumns(), 0);
  EXPECT_EQ(filter->GetNumberOfCorrections(), 0);

  // Then as if it had never been stopped, from the input it kept: the half-corrected
  // joints were put back, or they would be corrected twice.
  ExpectSame(ResultOf(filter), expected);
  EXPECT_EQ(filter->GetNumberOfCorrections(), 1);
  EXPECT_EQ(reads->Count, 1);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

// With threads the blocks run beside the calling thread (STDThread's own threads, the
// caller waiting): it reports their progress while they run, the reports rise to the end,
// and a stop asked on any of them takes effect once the blocks have returned.
TEST_F(ProgressAndStop, WithThreadsTheCallerReportsTheBlocksAndAStopWaitsForThem)
{
  const Result expected = Uninterrupted(Recording);
  const std::string was = vtkSMPTools::GetBackend();
  const vtkSmartPointer<vtkJitterCorrectionFilter> filter = OnTwoThreads(Recording);
  vtkNew<ProgressRecorder> watching;
  filter->AddObserver(vtkCommand::ProgressEvent, watching);
  ExpectSame(ResultOf(filter), expected);
  const std::vector<double> correcting = watching->ValuesOf("Correcting jitter");
  EXPECT_EQ(watching->OtherThreads, 0);
  // Reports from inside the blocks, between the first and the last.
  ASSERT_GE(correcting.size(), 4u);
  EXPECT_EQ(correcting.front(), 0.0);
  EXPECT_EQ(correcting.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(correcting.begin(), correcting.end()));

  // Stopped from inside the blocks.
  ExpectAStopAtOnceThenTheWholeAgain(
    filter, expected, [&] { filter->UpdateTimeStep(PoseAt); }, 1.0);
  vtkSMPTools::SetBackend(was.c_str());
}

// The threads all busy elsewhere, the calling thread corrects every block itself, one
// after the other: a stop asked in the first leaves the others undone and unreported.
TEST_F(ProgressAndStop, WithTheThreadsBusyAStopInTheFirstBlockEndsTheOthers)
{
  const Result expected = Uninterrupted(Recording);
  const std::string was = vtkSMPTools::GetBackend();
  const vtkSmartPointer<vtkJitterCorrectionFilter> filter = OnTwoThreads(Recording);
  ExpectSame(ResultOf(filter), expected);

  // A round of two pieces that hold the kept threads until the update is over.
  std::atomic<int> holding{ 0 };
  std::atomic<bool> release{ false };
  std::thread other(
    [&]
    {
      jitter::RunOnSmpThreads(2,
        [&](std::size_t)
        {
          holding.fetch_add(1);
          while (!release.load())
          {
            std::this_thread::yield();
          }
        });
    });
  while (holding.load() < 2)
  {
    std::this_thread::yield();
  }
  // In the first of the two blocks.
  ExpectAStopAtOnceThenTheWholeAgain(
    filter, expected,
    [&]
    {
      filter->UpdateTimeStep(PoseAt);
      release.store(true);
      other.join();
    },
    0.5);
  vtkSMPTools::SetBackend(was.c_str());
}

TEST_F(ProgressAndStop, AStopWhileTakingTheInputStepByStepStartsAgainNextTime)
{
  const jitter::JointTable table = MakeRecording(400, 5);
  auto configure = [&](CountingJointSource* source)
  {
    source->Times = table.Times;
    source->Positions = table.Positions;
    source->Joints = 5;
  };
  vtkNew<CountingJointSource> reference;
  configure(reference);
  vtkNew<vtkJitterCorrectionFilter> whole;
  whole->SetInputConnection(reference->GetOutputPort());
  const Result expected = ResultOf(whole);

  vtkNew<CountingJointSource> source;
  configure(source);
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  vtkNew<ProgressRecorder> progress;
  progress->StopIn = "Taking";
  progress->StopAt = 0.1; // of the whole execution: 40% of the steps
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->UpdateTimeStep(PoseAt);
  ASSERT_TRUE(progress->Stopped);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_GT(source->Executions, 100);
  EXPECT_LT(source->Executions, 250);
  // The first quarter of the execution, rising step after step.
  ExpectRisingWithin(progress->ValuesOf("Taking the recording in"), 0.0, 0.25);

  ExpectSame(ResultOf(filter), expected);
}

TEST_F(ProgressAndStop, AStoppedWriteLeavesTheTargetAsItWas)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(Recording.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  TemporaryFolder out;
  const std::string target = out.File("corrected.tsv");
  {
    std::ofstream(target) << "what was there before\n";
  }
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(target.c_str());
  vtkNew<ProgressRecorder> progress;
  progress->StopIn = "Writing";
  writer->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<MessageObserver> messages;
  writer->AddObserver(vtkCommand::ErrorEvent, messages);
  writer->Write();
  ASSERT_TRUE(progress->Stopped);
  EXPECT_EQ(writer->GetErrorCode(), vtkErrorCode::UserError);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(Contents(target) == "what was there before\n");
  EXPECT_EQ(out.Entries(), 1U); // no temporary file left
  ExpectRisingWithin(progress->ValuesOf("Writing corrected.tsv"), 0.0, 0.6);

  // Written in full the next time, as a writer that was never stopped writes it.
  writer->Write();
  EXPECT_EQ(writer->GetErrorCode(), vtkErrorCode::NoError);
  const std::string reference = out.File("reference.tsv");
  vtkNew<vtkJointSequenceWriter> plain;
  plain->SetInputConnection(filter->GetOutputPort());
  plain->SetFileName(reference.c_str());
  plain->Write();
  EXPECT_TRUE(Contents(target) == Contents(reference));
  EXPECT_GT(Contents(target).size(), 10000000U);
}

// InputPosition at every pose of `filter`'s output is `table`'s input, and the points are
// corrected somewhere.
void ExpectInputPositions(vtkJitterCorrectionFilter* filter, const jitter::JointTable& table)
{
  const std::size_t joints = table.Joints();
  std::size_t differing = 0;
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    filter->UpdateTimeStep(table.Times[p]);
    vtkPolyData* output = filter->GetOutput();
    vtkDataArray* input = output->GetPointData()->GetArray("InputPosition");
    ASSERT_NE(input, nullptr);
    ASSERT_EQ(input->GetNumberOfComponents(), 3);
    ASSERT_EQ(input->GetNumberOfTuples(), static_cast<vtkIdType>(joints));
    for (std::size_t j = 0; j < joints; ++j)
    {
      const double* expected = table.Positions.data() + (p * joints + j) * 3;
      double before[3];
      input->GetTuple(static_cast<vtkIdType>(j), before);
      ASSERT_EQ(
        std::vector<double>(before, before + 3), std::vector<double>(expected, expected + 3))
        << "pose " << p << ", joint " << j;
      double after[3];
      output->GetPoint(static_cast<vtkIdType>(j), after);
      differing += (after[0] != before[0] || after[1] != before[1] || after[2] != before[2]);
    }
  }
  EXPECT_GT(differing, table.Poses() / 100 * joints / 2); // a twitch every 97 poses
}

TEST(KeepInputPositions, IsOffByDefault)
{
  vtkNew<vtkJitterCorrectionFilter> filter;
  EXPECT_EQ(filter->GetKeepInputPositions(), 0);
  vtkNew<CountingJointSource> source;
  const jitter::JointTable table = MakeRecording(200, 3);
  source->Times = table.Times;
  source->Positions = table.Positions;
  source->Joints = 3;
  filter->SetInputConnection(source->GetOutputPort());
  filter->UpdateTimeStep(PoseAt);
  EXPECT_EQ(filter->GetOutput()->GetPointData()->GetArray("InputPosition"), nullptr);
}

TEST(KeepInputPositions, GivesTheInputBesideTheCorrectionFromAFile)
{
  TemporaryFolder folder;
  const jitter::JointTable table = MakeRecording(600, 4);
  const std::string file = folder.File("short.tsv");
  jitter::WriteJointTableFile(file, table);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->KeepInputPositionsOn();
  ExpectInputPositions(filter, table);
  // After a property change too: the originals of the earlier correction do not linger.
  filter->SetVelocityThreshold(3.0);
  ExpectInputPositions(filter, table);
}

TEST(KeepInputPositions, GivesTheInputBesideTheCorrectionStepByStep)
{
  const jitter::JointTable table = MakeRecording(600, 4);
  vtkNew<CountingJointSource> source;
  source->Times = table.Times;
  source->Positions = table.Positions;
  source->Joints = 4;
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->KeepInputPositionsOn();
  ExpectInputPositions(filter, table);
  filter->SetInterpolationMethod(vtkJitterCorrectionFilter::CUBIC);
  ExpectInputPositions(filter, table);
}

} // namespace
