// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointSequenceWriter.h"

#include "ExecutionProgress.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "JointTable.h"
#include "ProcessGroup.h"
#include "SmpBlocks.h"
#include "SmpThreads.h"
#include "Units.h"
#include "vtkJointArrays.h"
#include "vtkJointRecordingInBlocks.h"
#include "vtkJointRecordingKeys.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <memory>
#include <vector>

vtkStandardNewMacro(vtkJointSequenceWriter);

namespace
{

using MetadataList = std::vector<std::pair<std::string, std::string>>;

// Every process holds the recording's metadata, but one whose piece is empty may hold
// none: the first process's that has any.
MetadataList GatherMetadata(vtkMultiProcessController* group, const MetadataList& local)
{
  const std::vector<vtkIdType> counts =
    jitter::parallel::AllGather(group, static_cast<vtkIdType>(local.size()));
  std::vector<std::string> texts;
  for (const auto& [key, value] : local)
  {
    texts.push_back(key);
    texts.push_back(value);
  }
  texts = jitter::parallel::AllGather(group, texts);
  std::size_t offset = 0;
  for (const vtkIdType count : counts)
  {
    if (count > 0)
    {
      MetadataList metadata;
      for (vtkIdType k = 0; k < count; ++k, offset += 2)
      {
        metadata.emplace_back(texts[offset], texts[offset + 1]);
      }
      return metadata;
    }
  }
  return {};
}

} // namespace

struct vtkJointSequenceWriter::Internals
{
  explicit Internals(vtkAlgorithm* self)
    : Execution(self)
  {
  }
  jitter::ExecutionProgress Execution;
  jitter::Progress Writing; // of the file being written

  std::vector<double> Times; // the input's TIME_STEPS; empty for a single step
  std::size_t NextStep = 0;
  std::size_t Joints = 0; // of this process's piece

  // When the input is distributed, every step's pieces are gathered on the first process,
  // which alone writes. Null in a serial run.
  vtkMultiProcessController* Group = nullptr;
  std::vector<vtkIdType> Lengths; // of each process's part of a step: 1 + 3 x its joints
  std::vector<vtkIdType> Offsets;
  std::vector<double> Sent;
  std::vector<double> Received;

  // Rows go to the file as the steps arrive; nothing replaces FileName before Commit().
  jitter::JointTable Description; // names and unit, for the header
  std::unique_ptr<jitter::RecordingWriter> File;
  std::vector<double> Row;
  // The step's TrackingState point array (Kinect frames), for the formats that keep it.
  std::vector<jitter::TrackingState> States;

  void Reset()
  {
    this->NextStep = 0;
    this->Joints = 0;
    this->Group = nullptr;
    this->File.reset(); // removes an uncommitted temporary file
  }
};

//------------------------------------------------------------------------------
vtkJointSequenceWriter::vtkJointSequenceWriter()
  : Controller(vtkMultiProcessController::GetGlobalController())
  , Internal(new Internals(this))
{
  jitter::RunFormatBlocksWithSmpTools();
}

//------------------------------------------------------------------------------
void vtkJointSequenceWriter::SetController(vtkMultiProcessController* controller)
{
  if (this->Controller != controller)
  {
    this->Controller = controller;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMultiProcessController* vtkJointSequenceWriter::GetController()
{
  return this->Controller;
}

//------------------------------------------------------------------------------
vtkJointSequenceWriter::~vtkJointSequenceWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkJointSequenceWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkJointSequenceWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    internal.Times = vtkJointArrays::TimeSteps(inInfo);
    return 1;
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    // One time step per execution: the table is gathered over as many passes as steps.
    if (inInfo && internal.NextStep < internal.Times.size())
    {
      inInfo->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), internal.Times[internal.NextStep]);
    }
    if (inInfo)
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), this->Piece);
      inInfo->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), this->NumberOfPieces);
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkJointSequenceWriter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector*)
{
  const jitter::SmpThreadsScope threads; // SmpThreads.h
  Internals& internal = *this->Internal;
  const auto stages = internal.Execution.Stages();
  const std::size_t step = internal.NextStep;
  const std::size_t steps = std::max<std::size_t>(internal.Times.size(), 1);
  if (step == 0)
  {
    this->SetErrorCode(vtkErrorCode::NoError);
    const std::string file = this->FileName ? this->FileName : "";
    internal.Writing =
      internal.Execution.Stage("Writing " + file.substr(file.find_last_of("/\\") + 1), 0.0, 1.0);
    internal.Group =
      jitter::parallel::DistributedGroup(this->Controller, this->Piece, this->NumberOfPieces);
  }
  vtkMultiProcessController* group = internal.Group;
  const bool root = !group || group->GetLocalProcessId() == 0;

  // What this process holds of the step: a status, then three coordinates per joint.
  std::string problem;
  unsigned long code = vtkErrorCode::UnknownError;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  const vtkIdType points = input ? input->GetNumberOfPoints() : 0;
  if (step == 0 && points == 0 &&
      vtkJointRecordingKeys::RefusedUpstream(inputVector[0]->GetInformationObject(0)))
  {
    // Upstream refused its file or input and said why (or was stopped): nothing is written,
    // and nothing more is said.
    this->SetErrorCode(vtkErrorCode::UnknownError);
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    internal.Reset();
    return 1;
  }
  std::vector<std::string> names;
  std::string unit;
  std::string timeUnit;
  std::vector<std::pair<std::string, std::string>> metadata;
  std::string source;
  if (!this->FileName || !*this->FileName)
  {
    problem = "No FileName set: give the file to write (.c3d for a C3D, .csv for a comma "
              "separated table, any other name for a tab separated one).";
    code = vtkErrorCode::NoFileNameError;
  }
  else if (step == 0)
  {
    names = vtkJointArrays::JointNames(input);
    unit = vtkJointArrays::LengthUnitOf(input);
    timeUnit = vtkJointArrays::FieldText(input, vtkJointArrays::TimeUnit);
    metadata = vtkJointArrays::Metadata(input);
    source = vtkJointArrays::FieldText(input, vtkJointArrays::SourceFile);
    internal.Joints = static_cast<std::size_t>(points);
  }
  else if (static_cast<std::size_t>(points) != internal.Joints)
  {
    problem = std::string(this->FileName) + ": the number of points changes from " +
              std::to_string(internal.Joints) + " to " + std::to_string(points) + " at time step " +
              std::to_string(step);
  }
  internal.Sent.assign(1 + internal.Joints * 3, 0.0);
  internal.Sent[0] = problem.empty() ? 1.0 : 0.0;
  if (problem.empty() && points > 0)
  {
    vtkJointArrays::PointsAsDoubles(input, internal.Sent.data() + 1);
  }
  // Tracking states are kept in one process: a distributed recording is written without.
  internal.States.clear();
  vtkDataArray* states =
    input && !group ? input->GetPointData()->GetArray(vtkJointArrays::TrackingState) : nullptr;
  if (states && problem.empty() && states->GetNumberOfTuples() == points &&
      states->GetNumberOfComponents() == 1)
  {
    for (vtkIdType p = 0; p < points; ++p)
    {
      const double value = states->GetTuple1(p);
      internal.States.push_back(value >= 2.0   ? jitter::TrackingState::Tracked
                                : value >= 1.0 ? jitter::TrackingState::Inferred
                                               : jitter::TrackingState::NotTracked);
    }
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    this->SetErrorCode(code);
  }

  // The first step tells the first process how the table is made up.
  if (step == 0)
  {
    internal.Description = jitter::JointTable();
    std::vector<vtkIdType> joints{ points };
    std::vector<std::string> units{ unit };
    if (group)
    {
      joints = jitter::parallel::AllGather(group, points);
      names = jitter::parallel::AllGather(group, names);
      units = jitter::parallel::AllGather(group, units);
    }
    internal.Lengths.clear();
    internal.Offsets.clear();
    vtkIdType length = 0;
    for (vtkIdType count : joints)
    {
      internal.Offsets.push_back(length);
      internal.Lengths.push_back(1 + 3 * count);
      length += 1 + 3 * count;
    }
    internal.Received.assign(static_cast<std::size_t>(length), 0.0);
    vtkJointArrays::NameUnnamedJoints(names, 0);
    internal.Description.JointNames = std::move(names);
    // Timestamps go back in the unit they were read in (the first process's word).
    if (group)
    {
      timeUnit = jitter::parallel::AllGather(group, std::vector<std::string>{ timeUnit }).front();
    }
    if (jitter::FindTimeUnit(timeUnit))
    {
      internal.Description.TimeUnit = timeUnit;
    }
    internal.Description.Metadata = group ? GatherMetadata(group, metadata) : std::move(metadata);
    // The first process's word: every process has the same.
    if (group)
    {
      source = jitter::parallel::AllGather(group, std::vector<std::string>{ source }).front();
    }
    internal.Description.SourceFile = source;
    for (const std::string& u : units)
    {
      const std::string canonical = jitter::CanonicalLengthUnit(u);
      if (!canonical.empty())
      {
        internal.Description.LengthUnit = canonical;
        break;
      }
    }
  }

  // In one process, a recording that comes whole with its first step is written at once.
  int first = 0;
  int total = 0;
  // The whole recording at once holds positions only: with tracking states, step by step.
  // Kept by blocks of joints (a filter's own copy on threads), it is written a part at a
  // time from the blocks, without a pose-major copy of the whole.
  const bool atOnce = !group && step == 0 && problem.empty() && internal.States.empty();
  vtkInformation* connection = inputVector[0]->GetInformationObject(0);
  const auto poses = static_cast<long long>(steps);
  const vtkJointRecordingInBlocks* blocks =
    atOnce ? vtkJointRecordingKeys::FindInBlocks(connection, poses, points, first, total) : nullptr;
  vtkDoubleArray* whole = atOnce && !blocks
                            ? vtkJointRecordingKeys::Find(connection, poses, points, first, total)
                            : nullptr;
  if (whole || blocks)
  {
    if ((blocks ? this->WriteWhole(blocks) : this->WriteWhole(whole, first, total)) != DONE &&
        this->GetErrorCode() == vtkErrorCode::NoError)
    {
      this->SetErrorCode(vtkErrorCode::UnknownError);
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    internal.Reset();
    return 1;
  }

  if (group)
  {
    group->GatherV(internal.Sent.data(), internal.Received.data(),
      static_cast<vtkIdType>(internal.Sent.size()), internal.Lengths.data(),
      internal.Offsets.data(), 0);
  }
  else
  {
    internal.Received = internal.Sent;
  }

  // The first process writes, and tells the others whether to go on.
  int decision = GO_ON;
  if (root)
  {
    decision = this->WriteStep(step, steps);
  }
  if (group)
  {
    group->Broadcast(&decision, 1, 0);
  }
  if (decision == GO_ON)
  {
    ++internal.NextStep;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  if (decision == FAILED && this->GetErrorCode() == vtkErrorCode::NoError)
  {
    this->SetErrorCode(vtkErrorCode::UnknownError); // the first process said why
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  internal.Reset();
  return 1;
}

//------------------------------------------------------------------------------
vtkJointSequenceWriter::StepOutcome vtkJointSequenceWriter::WriteWhole(
  vtkDoubleArray* positions, int first, int total)
{
  Internals& internal = *this->Internal;
  const std::size_t steps = std::max<std::size_t>(internal.Times.size(), 1);
  const double* all = positions->GetPointer(0) + static_cast<std::size_t>(first) * 3;
  return this->WriteRows(
    0, steps, steps, all, static_cast<std::size_t>(total) * 3, internal.Joints * 3);
}

//------------------------------------------------------------------------------
vtkJointSequenceWriter::StepOutcome vtkJointSequenceWriter::WriteWhole(
  const vtkJointRecordingInBlocks* blocks)
{
  const std::size_t steps = std::max<std::size_t>(this->Internal->Times.size(), 1);
  const std::size_t count = blocks->GetNumberOfJoints() * 3;
  return this->WriteRows(0, steps, steps, nullptr, count, count, blocks);
}

//------------------------------------------------------------------------------
vtkJointSequenceWriter::StepOutcome vtkJointSequenceWriter::WriteStep(
  std::size_t step, std::size_t steps)
{
  Internals& internal = *this->Internal;
  // Every process's piece, in rank order, is one row: a status, then its coordinates.
  internal.Row.clear();
  for (std::size_t p = 0; p < internal.Lengths.size(); ++p)
  {
    const double* piece = internal.Received.data() + internal.Offsets[p];
    if (piece[0] != 1.0)
    {
      if (p > 0)
      {
        vtkErrorMacro(<< (this->FileName ? this->FileName : "") << ": process " << p
                      << " could not give time step " << step
                      << " (see its error); nothing is written");
      }
      internal.File.reset();
      return FAILED;
    }
    internal.Row.insert(internal.Row.end(), piece + 1, piece + internal.Lengths[p]);
  }
  return this->WriteRows(
    step, 1, steps, internal.Row.data(), internal.Row.size(), internal.Row.size());
}

//------------------------------------------------------------------------------
vtkJointSequenceWriter::StepOutcome vtkJointSequenceWriter::WriteRows(std::size_t step,
  std::size_t rows, std::size_t steps, const double* row, std::size_t stride, std::size_t count,
  const vtkJointRecordingInBlocks* blocks)
{
  Internals& internal = *this->Internal;
  const std::string file = this->FileName ? this->FileName : "";
  try
  {
    if (step == 0)
    {
      if (count == 0)
      {
        vtkErrorMacro(<< file << ": nothing to write, the input has no points");
        this->SetErrorCode(vtkErrorCode::UnknownError);
        return FAILED;
      }
      internal.File = jitter::OpenRecordingWriter(file, internal.Description);
    }
    if (rows == 1 && !internal.States.empty())
    {
      internal.File->AddTrackingStates(internal.States.data(), internal.States.size());
    }
    // Rows [from, from + n) of the recording: where they are, or copied out of the blocks.
    std::vector<double> copied;
    auto rowsAt = [&](std::size_t from, std::size_t n)
    {
      if (!blocks)
      {
        return row + (from - step) * stride;
      }
      copied.resize(n * count);
      blocks->CopyPoses(from, from + n, copied.data());
      return static_cast<const double*>(copied.data());
    };
    if (internal.Times.empty())
    {
      internal.File->WriteRow(0.0, rowsAt(step, 1), count);
    }
    else
    {
      // In about a hundred parts, for progress and stopping; large enough for a format
      // to format each in parallel.
      const std::size_t part = std::max<std::size_t>(4096, (steps + 99) / 100);
      for (std::size_t done = 0; done < rows; done += part)
      {
        internal.Writing.Report(static_cast<double>(step + done), static_cast<double>(steps));
        const std::size_t n = std::min(part, rows - done);
        internal.File->WriteRows(
          internal.Times.data() + step + done, rowsAt(step + done, n), n, stride, count);
      }
    }
    if (step + rows < steps)
    {
      return GO_ON;
    }
    internal.Writing.Report(1.0, 1.0); // a stop asked for now still leaves no file
    internal.File->Commit();
    internal.File.reset();
    return DONE;
  }
  catch (const jitter::Error& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
  catch (const jitter::Stopped&)
  {
    internal.Execution.MarkStopped();
    this->SetErrorCode(vtkErrorCode::UserError); // asked for: no message
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< file << ": not enough memory to write the table");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
  }
  internal.File.reset(); // removes the temporary file
  return FAILED;
}

//------------------------------------------------------------------------------
void vtkJointSequenceWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Piece: " << this->Piece << " of " << this->NumberOfPieces << "\n";
  os << indent << "Controller: " << this->Controller.GetPointer() << "\n";
}
