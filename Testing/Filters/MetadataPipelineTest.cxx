// SPDX-License-Identifier: BSD-3-Clause
// A recording's metadata through the pipeline: the reader shows every key and value as
// field data, the filter records each correction in processing_steps as the reference
// toolbox does, the writer writes them all back in order, and the arrays survive the
// legacy serialization ParaView moves data between processes with.
#include "FileContents.h"
#include "PipelineTestUtilities.h"
#include "TemporaryFolder.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointArrays.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"

#include "vtkCharArray.h"
#include "vtkCommunicator.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{

using jitter_testing::TemporaryFolder;
using Metadata = std::vector<std::pair<std::string, std::string>>;

const std::string Trim = "[{'processing_type': 'trim', 'start': 0.5}]";
const std::string DefaultStep =
  "{'processing_type': 'correct_jitter', 'velocity_threshold': 1.0, 'window': 5, "
  "'window_unit': 'poses', 'method': 'default', 'correct_twitches': True, "
  "'correct_jumps': True}";

// Four poses of one joint; 5 m in 1 s at pose 1 is a twitch.
std::string Recording(const std::string& preamble)
{
  return preamble + "Timestamp\tA_X\tA_Y\tA_Z\n0\t0\t0\t0\n1\t5\t0\t0\n2\t0\t0\t0\n3\t0\t0\t0\n";
}

std::string FieldText(vtkDataObject* data, const std::string& name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name.c_str()));
  return array && array->GetNumberOfValues() == 1 ? array->GetValue(0) : "(no such array)";
}

std::vector<std::string> Keys(vtkDataObject* data)
{
  std::vector<std::string> keys;
  auto* array = vtkStringArray::SafeDownCast(
    data->GetFieldData()->GetAbstractArray(vtkJointArrays::MetadataKeys));
  for (vtkIdType k = 0; array && k < array->GetNumberOfValues(); ++k)
  {
    keys.push_back(array->GetValue(k));
  }
  return keys;
}

// A reader of `path` (timestamps in seconds) into a filter with the default properties.
struct ReadAndCorrect
{
  explicit ReadAndCorrect(const std::string& path)
  {
    this->Reader->SetFileName(path.c_str());
    this->Reader->SetTimeUnit(vtkJointSequenceReader::SECONDS);
    this->Filter->SetInputConnection(this->Reader->GetOutputPort());
  }
  vtkNew<vtkJointSequenceReader> Reader;
  vtkNew<vtkJitterCorrectionFilter> Filter;
};

// read -> correct -> write, with the reader's time unit in seconds.
void Correct(const std::string& input, const std::string& output, int method)
{
  ReadAndCorrect pipeline(input);
  pipeline.Filter->SetInterpolationMethod(method);
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(pipeline.Filter->GetOutputPort());
  writer->SetFileName(output.c_str());
  ASSERT_EQ(writer->Write(), 1);
}

TEST(MetadataPipeline, TheReaderShowsEveryKeyBesideItsValue)
{
  TemporaryFolder folder;
  const std::string input = folder.File("in.tsv");
  jitter_testing::WriteFileBytes(
    input, Recording("Subject\tanna\nUnits\tcm\nDate recording\t2024-03-01\n"
                     "processing_steps\t" +
                     Trim + "\n"));
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(input.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  EXPECT_EQ(Keys(output),
    (std::vector<std::string>{ "Subject", "Units", "Date recording", "processing_steps" }));
  EXPECT_EQ(FieldText(output, "Subject"), "anna");
  EXPECT_EQ(FieldText(output, "Date recording"), "2024-03-01");
  EXPECT_EQ(FieldText(output, "processing_steps"), Trim);
  // The unit's key is said by the LengthUnit array, in its canonical spelling.
  EXPECT_EQ(FieldText(output, "LengthUnit"), "cm");
  EXPECT_EQ(output->GetFieldData()->GetAbstractArray("Units"), nullptr);
  EXPECT_EQ(vtkJointArrays::Metadata(output),
    (Metadata{ { "Subject", "anna" }, { "Units", "cm" }, { "Date recording", "2024-03-01" },
      { "processing_steps", Trim } }));
}

TEST(MetadataPipeline, TheFilterAppendsItsEntryAndLeavesTheInputAlone)
{
  TemporaryFolder folder;
  const std::string input = folder.File("in.tsv");
  jitter_testing::WriteFileBytes(
    input, Recording("Subject\tanna\nprocessing_steps\t" + Trim + "\n"));
  ReadAndCorrect pipeline(input);
  vtkJointSequenceReader* reader = pipeline.Reader;
  vtkJitterCorrectionFilter* filter = pipeline.Filter;
  filter->Update();
  const std::string once = "[{'processing_type': 'trim', 'start': 0.5}, " + DefaultStep + "]";
  EXPECT_EQ(FieldText(filter->GetOutput(), "processing_steps"), once);
  EXPECT_EQ(Keys(filter->GetOutput()), (std::vector<std::string>{ "Subject", "processing_steps" }));
  EXPECT_EQ(FieldText(reader->GetOutput(), "processing_steps"), Trim);

  // A property change corrects the input again: its entry replaces the previous one.
  filter->SetInterpolationMethod(vtkJitterCorrectionFilter::AKIMA);
  filter->SetWindowUnit(vtkJitterCorrectionFilter::MILLISECONDS);
  filter->SetWindow(1500);
  filter->Update();
  EXPECT_EQ(FieldText(filter->GetOutput(), "processing_steps"),
    "[{'processing_type': 'trim', 'start': 0.5}, {'processing_type': 'correct_jitter', "
    "'velocity_threshold': 1.0, 'window': 1.5, 'window_unit': 's', 'method': 'akima', "
    "'correct_twitches': True, 'correct_jumps': True}]");
}

TEST(MetadataPipeline, ReadCorrectWriteReadTwice)
{
  TemporaryFolder folder;
  const std::string input = folder.File("in.tsv");
  jitter_testing::WriteFileBytes(
    input, Recording("Subject\tanna\nLengthUnit\tm\nsystem\tkinect\n"));
  Correct(input, folder.File("once.tsv"), vtkJitterCorrectionFilter::DEFAULT);
  EXPECT_EQ(jitter_testing::ReadFileBytes(folder.File("once.tsv")),
    "Subject\tanna\nLengthUnit\tm\nsystem\tkinect\nprocessing_steps\t[" + DefaultStep + "]\n" +
      "Timestamp\tA_X\tA_Y\tA_Z\n0\t0\t0\t0\n1\t0\t0\t0\n2\t0\t0\t0\n3\t0\t0\t0\n");

  Correct(folder.File("once.tsv"), folder.File("twice.csv"), vtkJitterCorrectionFilter::QUADRATIC);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(folder.File("twice.csv").c_str());
  reader->Update();
  EXPECT_EQ(vtkJointArrays::Metadata(reader->GetOutput()),
    (Metadata{ { "Subject", "anna" }, { "LengthUnit", "m" }, { "system", "kinect" },
      { "processing_steps",
        "[" + DefaultStep +
          ", {'processing_type': 'correct_jitter', 'velocity_threshold': 1.0, 'window': 5, "
          "'window_unit': 'poses', 'method': 'interp1d_quadratic', 'correct_twitches': True, "
          "'correct_jumps': True}]" } }));
}

TEST(MetadataPipeline, ARecordingWithoutMetadataGetsAHistoryOnly)
{
  jitter_testing::CountingJointSource* source = jitter_testing::CountingJointSource::New();
  source->Times = { 0, 1, 2 };
  source->Joints = 1;
  source->Positions = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->Update();
  EXPECT_EQ(vtkJointArrays::Metadata(filter->GetOutput()),
    (Metadata{ { "processing_steps", "[" + DefaultStep + "]" } }));
  source->Delete();
}

TEST(MetadataPipeline, KeysThatWouldClashAreKeptUnderAnotherArrayName)
{
  TemporaryFolder folder;
  const std::string input = folder.File("in.tsv");
  jitter_testing::WriteFileBytes(
    input, Recording("TimeUnit\thours\nmetadata_version\t2\nKey:x\ty\nNumberOfJumps\t0\n"
                     "RecordingMetadataKeys\tz\n"));
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(input.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  // The project's own array is untouched: Auto took the 1 s step for milliseconds.
  EXPECT_EQ(FieldText(output, "TimeUnit"), "ms");
  EXPECT_EQ(FieldText(output, "Key:TimeUnit"), "hours");
  EXPECT_EQ(FieldText(output, "Key:metadata_version"), "2");
  EXPECT_EQ(FieldText(output, "Key:Key:x"), "y");
  EXPECT_EQ(FieldText(output, "Key:NumberOfJumps"), "0");
  EXPECT_EQ(FieldText(output, "Key:RecordingMetadataKeys"), "z");
  EXPECT_EQ(vtkJointArrays::Metadata(output),
    (Metadata{ { "TimeUnit", "hours" }, { "metadata_version", "2" }, { "Key:x", "y" },
      { "NumberOfJumps", "0" }, { "RecordingMetadataKeys", "z" } }));
}

TEST(MetadataPipeline, EveryKeySurvivesTheSerializationParaViewMovesDataWith)
{
  // ParaView moves data between processes (MPI, client and server) in VTK's legacy
  // format, which reads a field array named "metadata..." as its own keyword.
  TemporaryFolder folder;
  const std::string input = folder.File("in.tsv");
  jitter_testing::WriteFileBytes(input,
    Recording(
      "Subject\tanna\nmetadata_version\t2\nMetaData\tx y\nprocessing_steps\t" + Trim + "\n"));
  ReadAndCorrect pipeline(input);
  vtkJitterCorrectionFilter* filter = pipeline.Filter;
  filter->Update();
  vtkNew<vtkCharArray> buffer;
  ASSERT_EQ(vtkCommunicator::MarshalDataObject(filter->GetOutput(), buffer), 1);
  vtkNew<vtkPolyData> moved;
  ASSERT_EQ(vtkCommunicator::UnMarshalDataObject(buffer, moved), 1);
  EXPECT_EQ(moved->GetNumberOfPoints(), 1);
  EXPECT_EQ(vtkJointArrays::Metadata(moved), vtkJointArrays::Metadata(filter->GetOutput()));
  EXPECT_EQ(vtkJointArrays::Metadata(moved).size(), 4u);
}

} // namespace
