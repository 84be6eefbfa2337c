// SPDX-License-Identifier: BSD-3-Clause
// What the user is told when something is wrong, once: the algorithm that finds the
// problem says it, and those downstream of its empty output say nothing more (no warning
// of a single time step, no "nothing to write") while doing nothing.
#include "FormatRegistry.h"
#include "PipelineTestUtilities.h"
#include "TemporaryFolder.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"

#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace
{

using jitter_testing::CountingJointSource;
using jitter_testing::MessageObserver;
using jitter_testing::TemporaryFolder;

// Reader -> filter -> writer, each with its messages kept apart.
struct Pipeline
{
  Pipeline()
  {
    this->Filter->SetInputConnection(this->Reader->GetOutputPort());
    this->Writer->SetInputConnection(this->Filter->GetOutputPort());
    this->Watch(this->Reader, this->ReaderMessages);
    this->Watch(this->Filter, this->FilterMessages);
    this->Watch(this->Writer, this->WriterMessages);
  }
  static void Watch(vtkObject* object, MessageObserver* messages)
  {
    object->AddObserver(vtkCommand::ErrorEvent, messages);
    object->AddObserver(vtkCommand::WarningEvent, messages);
  }
  vtkNew<vtkJointSequenceReader> Reader;
  vtkNew<vtkJitterCorrectionFilter> Filter;
  vtkNew<vtkJointSequenceWriter> Writer;
  vtkNew<MessageObserver> ReaderMessages;
  vtkNew<MessageObserver> FilterMessages;
  vtkNew<MessageObserver> WriterMessages;
};

std::string GoodFile(const TemporaryFolder& folder)
{
  const std::string path = folder.File("good.tsv");
  std::ofstream(path) << "Timestamp\tHead_X\tHead_Y\tHead_Z\n0\t0\t1\t0\n0.1\t0\t1\t0\n"
                         "0.2\t0\t3\t0\n0.3\t0\t1\t0\n0.4\t0\t1\t0\n";
  return path;
}

std::string BadFile(const TemporaryFolder& folder)
{
  const std::string path = folder.File("bad.tsv");
  std::ofstream(path) << "Timestamp\tHead_X\tHead_Y\tHead_Z\n0\t1\t2\tthree\n";
  return path;
}

void ExpectSilent(const MessageObserver* messages)
{
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(messages->Warnings.empty())
    << (messages->Warnings.empty() ? "" : messages->Warnings[0]);
}

TEST(Messages, ABadFileIsSaidByTheReaderAlone)
{
  TemporaryFolder folder;
  Pipeline p;
  p.Reader->SetFileName(BadFile(folder).c_str());
  const std::string target = folder.File("out.tsv");
  p.Writer->SetFileName(target.c_str());
  EXPECT_EQ(p.Writer->Write(), 0);
  ASSERT_EQ(p.ReaderMessages->Errors.size(), 1U);
  EXPECT_NE(p.ReaderMessages->Errors[0].find("bad.tsv: line 2"), std::string::npos)
    << p.ReaderMessages->Errors[0];
  ExpectSilent(p.FilterMessages);
  ExpectSilent(p.WriterMessages);
  EXPECT_NE(p.Writer->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_EQ(p.Filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(Messages, ABadFileAfterAGoodOneAnnouncesNothingOfTheGoodOne)
{
  TemporaryFolder folder;
  Pipeline p;
  p.Reader->SetFileName(GoodFile(folder).c_str());
  p.Filter->Update();
  ASSERT_EQ(p.Filter->GetOutput()->GetNumberOfPoints(), 1);
  p.Reader->SetFileName(BadFile(folder).c_str());
  p.Filter->Update();
  EXPECT_EQ(p.ReaderMessages->Errors.size(), 1U);
  EXPECT_FALSE(
    p.Reader->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  ExpectSilent(p.FilterMessages);
  EXPECT_EQ(p.Filter->GetOutput()->GetNumberOfPoints(), 0);
  // And back to a good file: corrected again, nothing said.
  p.Reader->SetFileName(GoodFile(folder).c_str());
  p.Filter->Update();
  EXPECT_EQ(p.Filter->GetOutput()->GetNumberOfPoints(), 1);
  EXPECT_EQ(p.ReaderMessages->Errors.size(), 1U);
  ExpectSilent(p.FilterMessages);
}

TEST(Messages, ABadParameterIsSaidByTheFilterAlone)
{
  TemporaryFolder folder;
  Pipeline p;
  p.Reader->SetFileName(GoodFile(folder).c_str());
  p.Filter->SetVelocityThreshold(-1.0);
  const std::string target = folder.File("out.tsv");
  p.Writer->SetFileName(target.c_str());
  EXPECT_EQ(p.Writer->Write(), 0);
  ExpectSilent(p.ReaderMessages);
  ASSERT_EQ(p.FilterMessages->Errors.size(), 1U);
  EXPECT_NE(p.FilterMessages->Errors[0].find("VelocityThreshold"), std::string::npos);
  ExpectSilent(p.WriterMessages);
  EXPECT_FALSE(std::filesystem::exists(target));
}

TEST(Messages, AnEmptyInputOfItsOwnIsStillSaidByTheWriter)
{
  // Nothing refused upstream: an empty polydata given to the writer is its own problem.
  TemporaryFolder folder;
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputData(empty);
  const std::string target = folder.File("out.tsv");
  writer->SetFileName(target.c_str());
  vtkNew<MessageObserver> messages;
  writer->AddObserver(vtkCommand::ErrorEvent, messages);
  EXPECT_EQ(writer->Write(), 0);
  ASSERT_EQ(messages->Errors.size(), 1U);
  EXPECT_NE(messages->Errors[0].find("nothing to write"), std::string::npos);
}

TEST(Messages, ASinglePoseStillSaysThereIsNoMotion)
{
  vtkNew<CountingJointSource> source;
  source->Times = { 0.0 };
  source->Positions = { 1.0, 2.0, 3.0 };
  source->Joints = 1;
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  vtkNew<MessageObserver> messages;
  filter->AddObserver(vtkCommand::WarningEvent, messages);
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->Update();
  ASSERT_EQ(messages->Warnings.size(), 1U);
  EXPECT_NE(messages->Warnings[0].find("single time step"), std::string::npos);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 1);
  // Parameters that could never correct anything are an error even so.
  filter->SetVelocityThreshold(-1.0);
  filter->Update();
  ASSERT_EQ(messages->Errors.size(), 1U);
  EXPECT_NE(messages->Errors[0].find("VelocityThreshold"), std::string::npos);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

} // namespace
