// SPDX-License-Identifier: BSD-3-Clause
// Piece requests in one process: the reader gives piece r of N as a block of joints, the
// filter corrects just those joints (the same values as in the whole recording) and the
// writer writes the piece it asks for. The distributed runs themselves are tested under
// mpirun in Testing/Python/test_mpi_identical.py.
#include "GoldenCases.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace
{

std::string Sample()
{
  return std::string(JITTER_DATA_DIR) + "/sample_recording.tsv";
}

std::vector<std::string> Names(vtkPolyData* data)
{
  std::vector<std::string> names;
  auto* array = vtkStringArray::SafeDownCast(data->GetPointData()->GetAbstractArray("JointName"));
  for (vtkIdType j = 0; array && j < array->GetNumberOfValues(); ++j)
  {
    names.push_back(array->GetValue(j));
  }
  return names;
}

std::vector<double> Coordinates(vtkPolyData* data)
{
  std::vector<double> xyz(static_cast<std::size_t>(3 * data->GetNumberOfPoints()));
  for (vtkIdType j = 0; j < data->GetNumberOfPoints(); ++j)
  {
    data->GetPoint(j, xyz.data() + 3 * j);
  }
  return xyz;
}

// Bones as pairs of joint names, which do not depend on where the piece starts.
std::set<std::pair<std::string, std::string>> Bones(vtkPolyData* data)
{
  const std::vector<std::string> names = Names(data);
  std::set<std::pair<std::string, std::string>> bones;
  vtkIdType n = 0;
  const vtkIdType* ends = nullptr;
  vtkCellArray* lines = data->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(n, ends);)
  {
    bones.emplace(
      names.at(static_cast<std::size_t>(ends[0])), names.at(static_cast<std::size_t>(ends[1])));
  }
  return bones;
}

vtkIdType Total(vtkPolyData* data, const char* name)
{
  auto* array = vtkIdTypeArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array ? array->GetValue(0) : -1;
}

TEST(Pieces, ReaderGivesContiguousBlocksOfJointsThatMakeUpTheWhole)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(Sample().c_str());
  reader->UpdateTimeStep(1.0);
  vtkNew<vtkPolyData> whole;
  whole->DeepCopy(reader->GetOutput());
  ASSERT_EQ(whole->GetNumberOfPoints(), 6);
  const auto wholeBones = Bones(whole);
  ASSERT_EQ(wholeBones.size(), 5u);

  for (int pieces = 1; pieces <= 8; ++pieces) // more pieces than joints too
  {
    std::vector<std::string> names;
    std::vector<double> xyz;
    std::size_t bones = 0;
    for (int piece = 0; piece < pieces; ++piece)
    {
      reader->UpdateTimeStep(1.0, piece, pieces);
      vtkPolyData* part = reader->GetOutput();
      const vtkIdType expected = 6 * (piece + 1) / pieces - 6 * piece / pieces;
      ASSERT_EQ(part->GetNumberOfPoints(), expected) << piece << " of " << pieces;
      EXPECT_EQ(part->GetNumberOfVerts(), expected);
      for (const auto& bone : Bones(part))
      {
        EXPECT_EQ(wholeBones.count(bone), 1u) << bone.first << "-" << bone.second;
        ++bones;
      }
      const auto partNames = Names(part);
      names.insert(names.end(), partNames.begin(), partNames.end());
      const auto partXyz = Coordinates(part);
      xyz.insert(xyz.end(), partXyz.begin(), partXyz.end());
      EXPECT_NE(part->GetFieldData()->GetAbstractArray("LengthUnit"), nullptr);
    }
    EXPECT_EQ(names, Names(whole)) << pieces << " pieces";
    EXPECT_EQ(xyz, Coordinates(whole)) << pieces << " pieces";
    if (pieces == 1)
    {
      EXPECT_EQ(bones, 5u);
    }
    EXPECT_LE(bones, 5u); // a bone across two pieces is in neither
  }

  // Joints 0-2 and 3-5: Head-Neck and Neck-SpineBase in the first, no bone in the second
  // (its hands and foot hang from SpineBase, which is in the first).
  reader->UpdateTimeStep(1.0, 0, 2);
  EXPECT_EQ(Bones(reader->GetOutput()).size(), 2u);
  reader->UpdateTimeStep(1.0, 1, 2);
  EXPECT_EQ(Bones(reader->GetOutput()).size(), 0u);
}

TEST(Pieces, FilterCorrectsThePieceAsInTheWholeRecording)
{
  const std::string input = jitter_testing::GoldenDirectory() + "/variable15.tsv";
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(input.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetInterpolationMethod(vtkJitterCorrectionFilter::CUBIC);
  filter->SetController(nullptr); // one process: pieces are streamed, not distributed
  filter->UpdateInformation();
  vtkInformation* info = filter->GetOutputInformation(0);
  const int steps = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  // A copy: a property change makes the filter announce its time steps again, anew.
  const double* announced = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const std::vector<double> times(announced, announced + steps);

  std::vector<std::vector<double>> whole;
  for (int s = 0; s < steps; ++s)
  {
    filter->UpdateTimeStep(times[s]);
    whole.push_back(Coordinates(filter->GetOutput()));
  }
  const int corrections = filter->GetNumberOfCorrections();
  const vtkIdType wholeTotal = Total(filter->GetOutput(), "NumberOfCorrectedPoints");
  ASSERT_GT(wholeTotal, 0);
  const vtkIdType wholeEvents =
    vtkTable::SafeDownCast(filter->GetOutputDataObject(1))->GetNumberOfRows();

  // Piece 1 of 2 holds joints 2-4 of 5.
  vtkIdType pieceEvents = 0;
  for (int s = 0; s < steps; ++s)
  {
    filter->UpdateTimeStep(times[s], 1, 2);
    vtkPolyData* part = filter->GetOutput();
    ASSERT_EQ(part->GetNumberOfPoints(), 3);
    const std::vector<double> expected(whole[s].begin() + 6, whole[s].end());
    ASSERT_EQ(Coordinates(part), expected) << "step " << s;
    pieceEvents = vtkTable::SafeDownCast(filter->GetOutputDataObject(1))->GetNumberOfRows();
  }
  // Corrected once more, for the new piece only, and not again for its later steps.
  EXPECT_EQ(filter->GetNumberOfCorrections(), corrections + 1);
  EXPECT_GT(pieceEvents, 0);
  EXPECT_LT(pieceEvents, wholeEvents);
  EXPECT_GT(Total(filter->GetOutput(), "NumberOfCorrectedPoints"), 0);
  EXPECT_LT(Total(filter->GetOutput(), "NumberOfCorrectedPoints"), wholeTotal);

  // Back to the whole recording: the whole figures again.
  filter->UpdateTimeStep(times[0], 0, 1);
  EXPECT_EQ(Total(filter->GetOutput(), "NumberOfCorrectedPoints"), wholeTotal);
  EXPECT_EQ(Coordinates(filter->GetOutput()), whole[0]);

  // A property change on a piece starts again from the piece's input: the piece of the
  // whole recording corrected with the new properties (then with holds only).
  filter->UpdateTimeStep(times[0], 1, 2);
  for (const double window : { 8.0, 1.0 })
  {
    filter->SetInterpolationMethod(vtkJitterCorrectionFilter::PCHIP);
    filter->SetVelocityThreshold(0.5);
    filter->SetWindow(window);
    vtkNew<vtkJointSequenceReader> freshReader;
    freshReader->SetFileName(input.c_str());
    vtkNew<vtkJitterCorrectionFilter> fresh;
    fresh->SetInputConnection(freshReader->GetOutputPort());
    fresh->SetController(nullptr);
    fresh->SetInterpolationMethod(vtkJitterCorrectionFilter::PCHIP);
    fresh->SetVelocityThreshold(0.5);
    fresh->SetWindow(window);
    int changed = 0;
    for (int s = 0; s < steps; ++s)
    {
      fresh->UpdateTimeStep(times[s]);
      const std::vector<double> all = Coordinates(fresh->GetOutput());
      const std::vector<double> expected(all.begin() + 6, all.end());
      filter->UpdateTimeStep(times[s], 1, 2);
      ASSERT_EQ(Coordinates(filter->GetOutput()), expected)
        << "window " << window << ", step " << s;
      changed += expected != std::vector<double>(whole[s].begin() + 6, whole[s].end());
    }
    EXPECT_GT(changed, 0) << "window " << window;
  }
}

TEST(Pieces, WriterWritesThePieceItAsksFor)
{
  char pattern[] = "/tmp/jitter-pieces-XXXXXX.tsv";
  const int fd = ::mkstemps(pattern, 4);
  ASSERT_GE(fd, 0);
  ::close(fd);
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(Sample().c_str());
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort());
  writer->SetFileName(pattern);
  writer->SetController(nullptr);
  writer->SetNumberOfPieces(2);
  writer->SetPiece(1);
  ASSERT_EQ(writer->Write(), 1);
  std::ifstream in(pattern);
  // The sample's metadata line, then the header of the piece's joints only.
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "Subject\tsynthetic sample");
  std::getline(in, line);
  EXPECT_EQ(line, "LengthUnit\tm");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
    "Timestamp\tHandLeft_X\tHandLeft_Y\tHandLeft_Z\tHandRight_X\tHandRight_Y\tHandRight_Z\t"
    "FootLeft_X\tFootLeft_Y\tFootLeft_Z");
  std::remove(pattern);
}

} // namespace
