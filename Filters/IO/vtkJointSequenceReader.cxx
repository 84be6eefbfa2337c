// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointSequenceReader.h"

#include "ExecutionProgress.h"
#include "FormatRegistry.h"
#include "FrameFolder.h"
#include "JitterError.h"
#include "ProcessGroup.h"
#include "Skeleton.h"
#include "SmpBlocks.h"
#include "SmpThreads.h"
#include "TimeSteps.h"
#include "Units.h"
#include "vtkJointArrays.h"
#include "vtkJointRecordingKeys.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkInformationStringVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkJointSequenceReader);

static_assert(
  vtkJointSequenceReader::HUNDRED_NANOSECONDS == static_cast<int>(jitter::NumberOfTimeUnits),
  "the time units differ from the core's (0 is Auto, then the core's table)");

namespace
{
// The positions as parsed, kept alive by the array that wraps them (through the array's
// information) rather than copied into it: the array may outlive the reader's table,
// held by a consumer.
class ParsedPositions : public vtkObject
{
public:
  static ParsedPositions* New();
  vtkTypeMacro(ParsedPositions, vtkObject);
  std::vector<double> Values;
};
vtkStandardNewMacro(ParsedPositions);

vtkInformationObjectBaseKey* ParsedPositionsKey()
{
  // Never deleted, as vtkJointRecordingKeys' own keys.
  static auto* const key =
    new vtkInformationObjectBaseKey("PARSED_POSITIONS", "vtkJointSequenceReader");
  return key;
}

// An array of the table's positions, which it takes from the table without a copy.
vtkSmartPointer<vtkDoubleArray> PositionArray(std::vector<double>& positions)
{
  vtkNew<ParsedPositions> owner;
  owner->Values.swap(positions);
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetNumberOfComponents(3);
  array->SetArray(owner->Values.data(), static_cast<vtkIdType>(owner->Values.size()), 1);
  array->GetInformation()->Set(ParsedPositionsKey(), owner);
  return array;
}
} // namespace

struct vtkJointSequenceReader::Internals
{
  explicit Internals(vtkAlgorithm* self)
    : Execution(self)
  {
  }
  jitter::ExecutionProgress Execution;
  std::vector<std::string> MoreFiles; // the frames after FileName, when several are given
  bool Loaded = false;
  jitter::JointTable Table; // its positions moved to Positions
  // Every time step, also given whole to the consumers that need them all at once
  // (vtkJointRecordingKeys), so they take the recording in one execution.
  vtkSmartPointer<vtkDoubleArray> Positions;
  // Whether Positions were handed over since the file was read (HandOverRecording): once
  // only, the positions read again being kept for the consumers that ask next.
  bool HandedOver = false;
  std::vector<std::pair<std::size_t, std::size_t>> Bones; // joint indices of the file
  vtkSmartPointer<vtkStringArray> TimeUnit;
  // MetadataKeys, the values, then SourceFile (a C3D read): made once, shared by every step.
  std::vector<vtkSmartPointer<vtkStringArray>> TextFields;

  // The piece last asked for: a contiguous block of joints [FirstJoint, EndJoint).
  int Piece = -1;
  int Pieces = 0;
  std::size_t FirstJoint = 0;
  std::size_t EndJoint = 0;
  // Shared by every time step's output of that piece: they do not change with time, and
  // sharing them lets downstream filters keep them once instead of once per step.
  vtkSmartPointer<vtkStringArray> PieceNames;
  vtkSmartPointer<vtkStringArray> LengthUnit;
  vtkSmartPointer<vtkCellArray> PieceVertices;
  vtkSmartPointer<vtkCellArray> PieceBones;

  // The recording of the reader's files, its times in seconds; throws jitter::Error or
  // jitter::Stopped.
  jitter::JointTable Read(vtkJointSequenceReader* self) const
  {
    const std::string file = self->GetFileName();
    const jitter::Progress progress =
      this->Execution.Stage("Reading " + file.substr(file.find_last_of("/\\") + 1), 0.0, 1.0);
    jitter::JointTable table;
    if (this->MoreFiles.empty())
    {
      table = jitter::ReadJointTableFile(file, &progress);
    }
    else
    {
      std::vector<std::string> files{ file };
      files.insert(files.end(), this->MoreFiles.begin(), this->MoreFiles.end());
      table = jitter::ReadFrameFiles(files, &progress);
    }
    progress.Report(1.0, 1.0);
    // The property's values: auto, then the core's table of units in order.
    const int unit = self->GetTimeUnit();
    jitter::ConvertTimes(table,
      unit == vtkJointSequenceReader::AUTO ? "auto" : jitter::TimeUnitTable[unit - 1].Name, file);
    if (self->GetTreatNotTrackedAsMissing())
    {
      jitter::TreatNotTrackedAsMissing(table);
    }
    return table;
  }

  void SelectPiece(int piece, int pieces)
  {
    if (piece == this->Piece && pieces == this->Pieces)
    {
      return;
    }
    this->Piece = piece;
    this->Pieces = pieces;
    const std::size_t joints = this->Table.Joints();
    const auto p = static_cast<std::size_t>(std::max(0, piece));
    const auto n = static_cast<std::size_t>(std::max(1, pieces));
    this->FirstJoint = std::min(joints, joints * p / n);
    this->EndJoint = std::min(joints, joints * (p + 1) / n);

    const auto first = static_cast<vtkIdType>(this->FirstJoint);
    const auto count = static_cast<vtkIdType>(this->EndJoint - this->FirstJoint);
    this->PieceNames = vtkSmartPointer<vtkStringArray>::New();
    this->PieceNames->SetName(vtkJointArrays::JointName);
    this->PieceNames->SetNumberOfValues(count);
    this->PieceVertices = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType j = 0; j < count; ++j)
    {
      this->PieceNames->SetValue(j, this->Table.JointNames[static_cast<std::size_t>(first + j)]);
      this->PieceVertices->InsertNextCell(1, &j);
    }
    // A bone whose ends fall in different pieces is drawn by neither.
    this->PieceBones = nullptr;
    for (const auto& [from, to] : this->Bones)
    {
      if (from >= this->FirstJoint && from < this->EndJoint && to >= this->FirstJoint &&
          to < this->EndJoint)
      {
        if (!this->PieceBones)
        {
          this->PieceBones = vtkSmartPointer<vtkCellArray>::New();
        }
        const vtkIdType ends[2] = { static_cast<vtkIdType>(from) - first,
          static_cast<vtkIdType>(to) - first };
        this->PieceBones->InsertNextCell(2, ends);
      }
    }
  }
};

//------------------------------------------------------------------------------
vtkJointSequenceReader::vtkJointSequenceReader()
  : Internal(new Internals(this))
{
  this->SetNumberOfInputPorts(0);
  jitter::RunFormatBlocksWithSmpTools();
}

//------------------------------------------------------------------------------
vtkJointSequenceReader::~vtkJointSequenceReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkJointSequenceReader::SetFileName(const char* name)
{
  const bool same = (name && this->FileName && std::strcmp(name, this->FileName) == 0) ||
                    (!name && !this->FileName);
  if (same && this->Internal->MoreFiles.empty())
  {
    return;
  }
  delete[] this->FileName;
  this->FileName = nullptr;
  if (name)
  {
    this->FileName = new char[std::strlen(name) + 1];
    std::strcpy(this->FileName, name);
  }
  this->Internal->MoreFiles.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkJointSequenceReader::AddFileName(const char* name)
{
  if (!name)
  {
    return;
  }
  if (!this->FileName)
  {
    this->SetFileName(name);
    return;
  }
  this->Internal->MoreFiles.emplace_back(name);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkJointSequenceReader::RemoveAllFileNames()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkJointSequenceReader::GetNumberOfFileNames() const
{
  return (this->FileName ? 1 : 0) + static_cast<int>(this->Internal->MoreFiles.size());
}

//------------------------------------------------------------------------------
vtkIdType vtkJointSequenceReader::GetNumberOfPoses() const
{
  return this->Internal->Loaded ? static_cast<vtkIdType>(this->Internal->Table.Poses()) : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkJointSequenceReader::GetNumberOfJoints() const
{
  return this->Internal->Loaded ? static_cast<vtkIdType>(this->Internal->Table.Joints()) : 0;
}

//------------------------------------------------------------------------------
const char* vtkJointSequenceReader::GetJointName(vtkIdType index) const
{
  const std::vector<std::string>& names = this->Internal->Table.JointNames;
  return this->Internal->Loaded && index >= 0 && static_cast<std::size_t>(index) < names.size()
           ? names[static_cast<std::size_t>(index)].c_str()
           : nullptr;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkJointSequenceReader::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Internal->Execution.ModifiedTime());
}

//------------------------------------------------------------------------------
int vtkJointSequenceReader::CanReadFile(const char* fileName)
{
  return fileName && jitter::CanReadJointTableFile(fileName) ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkJointSequenceReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const jitter::SmpThreadsScope threads; // SmpThreads.h
  Internals& internal = *this->Internal;
  internal.Loaded = false;
  internal.Table = jitter::JointTable();
  internal.Bones.clear();
  internal.Positions = nullptr;
  internal.HandedOver = false;
  internal.TextFields.clear();
  internal.Piece = -1;
  // Nothing of an earlier file is announced while this one is read, or if it is refused.
  vtkInformation* announced = outputVector->GetInformationObject(0);
  announced->Remove(vtkJointRecordingKeys::JOINT_NAMES());
  announced->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  announced->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  // Consumers give an empty output without a message of their own until the file is read.
  vtkJointRecordingKeys::SetRefused(announced, true);
  this->SetErrorCode(vtkErrorCode::NoError);
  // The abort flag is the executive's to clear before RequestData only: one left over from
  // a stopped read must not stop this one.
  this->SetAbortExecute(0);
  internal.Execution.ClearStopped();
  const auto stages = internal.Execution.Stages();
  // A bad file is reported once, clearly, and gives an empty output; the pipeline itself
  // carries on (returning failure would add the executive's own, much less readable,
  // report). ErrorCode tells programs what happened.
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName set: give the recording (.tsv, .csv, .txt, .trc, .c3d, .json, "
                  ".xlsx, .mat, or a folder of frames) to read.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 1;
  }
  if (!this->ReadTable(internal.Table))
  {
    return 1;
  }
  jitter::JointTable& table = internal.Table;
  internal.Positions = PositionArray(table.Positions); // kept once, in the array

  internal.LengthUnit = vtkSmartPointer<vtkStringArray>::New();
  internal.LengthUnit->SetName(vtkJointArrays::LengthUnit);
  internal.LengthUnit->InsertNextValue(table.LengthUnit);
  internal.TimeUnit = vtkSmartPointer<vtkStringArray>::New();
  internal.TimeUnit->SetName(vtkJointArrays::TimeUnit);
  internal.TimeUnit->InsertNextValue(table.TimeUnit);
  internal.TextFields = vtkJointArrays::MetadataArrays(table.Metadata);
  if (!table.SourceFile.empty())
  {
    internal.TextFields.push_back(
      vtkJointArrays::TextArray(vtkJointArrays::SourceFile, table.SourceFile));
  }
  if (this->ConnectSkeleton)
  {
    internal.Bones = jitter::SkeletonBones(table.JointNames);
  }
  for (const std::string& warning : table.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  internal.Loaded = true;

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkJointRecordingKeys::SetRefused(outInfo, false);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), table.Times.data(),
    static_cast<int>(table.Times.size()));
  const double range[2] = { table.Times.front(), table.Times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  // Joints are independent: a piece is a block of them, at every time step.
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Remove(vtkJointRecordingKeys::JOINT_NAMES());
  for (const std::string& name : table.JointNames)
  {
    outInfo->Append(vtkJointRecordingKeys::JOINT_NAMES(), name.c_str());
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkJointSequenceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const jitter::SmpThreadsScope threads; // SmpThreads.h
  Internals& internal = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (!internal.Loaded)
  {
    output->Initialize(); // RequestInformation has reported why
    return 1;
  }
  if (!internal.Positions && !this->ReadPositionsAgain())
  {
    output->Initialize();
    return 1;
  }
  const jitter::JointTable& table = internal.Table;

  std::size_t step = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    step = jitter::StepAtTime(
      table.Times, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }

  int piece = 0;
  int pieces = 1;
  jitter::parallel::RequestedPiece(outInfo, piece, pieces);
  internal.SelectPiece(piece, pieces);

  const auto joints = static_cast<vtkIdType>(internal.EndJoint - internal.FirstJoint);
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(joints);
  std::copy_n(internal.Positions->GetPointer(0) + (step * table.Joints() + internal.FirstJoint) * 3,
    joints * 3, coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);

  output->SetPoints(points);
  output->SetVerts(internal.PieceVertices);
  if (internal.PieceBones)
  {
    output->SetLines(internal.PieceBones);
  }
  output->GetPointData()->AddArray(internal.PieceNames);
  if (!table.TrackingStates.empty())
  {
    // Kinect's own values, so that ParaView colours by them with their meaning.
    auto states = vtkSmartPointer<vtkUnsignedCharArray>::New();
    states->SetName(vtkJointArrays::TrackingState);
    states->SetNumberOfTuples(joints);
    const jitter::TrackingState* from =
      table.TrackingStates.data() + step * table.Joints() + internal.FirstJoint;
    for (vtkIdType j = 0; j < joints; ++j)
    {
      states->SetValue(j, static_cast<unsigned char>(from[j]));
    }
    output->GetPointData()->AddArray(states);
  }
  output->GetFieldData()->AddArray(internal.LengthUnit);
  output->GetFieldData()->AddArray(internal.TimeUnit);
  for (vtkStringArray* array : internal.TextFields)
  {
    output->GetFieldData()->AddArray(array);
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), table.Times[step]);
  // The whole recording goes along only when every step is the same but for its points
  // (the keys' promise): tracking states differ from step to step, so a recording with
  // them is taken step by step.
  if (table.TrackingStates.empty())
  {
    // Handed over, the whole recording is its consumer's, which corrects it where it is
    // instead of copying it; the file is read again if the reader is asked again.
    const bool give = this->HandOverRecording && !internal.HandedOver && internal.FirstJoint == 0 &&
                      internal.EndJoint == table.Joints();
    vtkJointRecordingKeys::Attach(output, internal.Positions, static_cast<int>(internal.FirstJoint),
      static_cast<int>(internal.EndJoint), static_cast<int>(table.Joints()), give);
    if (give)
    {
      internal.Positions = nullptr;
      internal.HandedOver = true;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkJointSequenceReader::ReadPositionsAgain()
{
  Internals& internal = *this->Internal;
  const auto stages = internal.Execution.Stages();
  jitter::JointTable again;
  if (!this->ReadTable(again))
  {
    return false;
  }
  if (again.Times != internal.Table.Times || again.JointNames != internal.Table.JointNames)
  {
    vtkErrorMacro(<< this->FileName
                  << ": the file has changed since it was opened (its poses or joints differ): "
                     "open it again");
    return false;
  }
  internal.Positions = PositionArray(again.Positions);
  return true;
}

//------------------------------------------------------------------------------
bool vtkJointSequenceReader::ReadTable(jitter::JointTable& table)
{
  Internals& internal = *this->Internal;
  try
  {
    table = internal.Read(this);
    return true;
  }
  catch (const jitter::Error& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
  }
  catch (const jitter::Stopped&)
  {
    internal.Execution.MarkStopped(); // asked for: no error, and read again next time
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< this->FileName << ": not enough memory to read the file");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkJointSequenceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfFileNames: " << this->GetNumberOfFileNames() << "\n";
  os << indent << "ConnectSkeleton: " << this->ConnectSkeleton << "\n";
  os << indent << "TreatNotTrackedAsMissing: " << this->TreatNotTrackedAsMissing << "\n";
  os << indent << "TimeUnit: " << this->TimeUnit << "\n";
  os << indent << "HandOverRecording: " << this->HandOverRecording << "\n";
  os << indent << "NumberOfPoses: " << this->GetNumberOfPoses() << "\n";
  os << indent << "NumberOfJoints: " << this->GetNumberOfJoints() << "\n";
}
