// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointSequenceReader.h"

#include "JitterError.h"
#include "JointTableParser.h"
#include "Skeleton.h"
#include "TimeSteps.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

vtkStandardNewMacro(vtkJointSequenceReader);

struct vtkJointSequenceReader::Internals
{
  bool Loaded = false;
  jitter::JointTable Table;
  // Shared by every time step's output: they do not change with time, and sharing them
  // lets downstream filters keep them once instead of once per step.
  vtkSmartPointer<vtkStringArray> JointNames;
  vtkSmartPointer<vtkStringArray> LengthUnit;
  vtkSmartPointer<vtkCellArray> Vertices;
  vtkSmartPointer<vtkCellArray> Bones;
};

//------------------------------------------------------------------------------
vtkJointSequenceReader::vtkJointSequenceReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkJointSequenceReader::~vtkJointSequenceReader()
{
  this->SetFileName(nullptr);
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
int vtkJointSequenceReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  std::FILE* file = std::fopen(fileName, "rb");
  if (!file)
  {
    return 0;
  }
  // The signature of one of the formats within the first lines is enough to claim it.
  char buffer[4096];
  const std::size_t got = std::fread(buffer, 1, sizeof(buffer) - 1, file);
  std::fclose(file);
  buffer[got] = '\0';
  const char* line = buffer;
  if (std::strncmp(line, "\xEF\xBB\xBF", 3) == 0)
  {
    line += 3;
  }
  for (; line && *line; line = std::strchr(line, '\n'))
  {
    while (*line == '\n' || *line == '\r' || *line == ' ')
    {
      ++line;
    }
    if (strncasecmp(line, "timestamp", 9) == 0 || strncasecmp(line, "pathfiletype", 12) == 0 ||
        strncasecmp(line, "no_of_frames", 12) == 0)
    {
      return 1;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkJointSequenceReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  internal.Loaded = false;
  internal.Table = jitter::JointTable();
  this->SetErrorCode(vtkErrorCode::NoError);
  // A bad file is reported once, clearly, and gives an empty output; the pipeline itself
  // carries on (returning failure would add the executive's own, much less readable,
  // report). ErrorCode tells programs what happened.
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName set: give the joint table (.tsv, .csv or .txt) to read.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 1;
  }
  try
  {
    internal.Table = jitter::ReadJointTableFile(this->FileName);
  }
  catch (const jitter::Error& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< this->FileName << ": not enough memory to read the file");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return 1;
  }
  const jitter::JointTable& table = internal.Table;

  internal.JointNames = vtkSmartPointer<vtkStringArray>::New();
  internal.JointNames->SetName("JointName");
  internal.JointNames->SetNumberOfValues(static_cast<vtkIdType>(table.Joints()));
  for (std::size_t j = 0; j < table.Joints(); ++j)
  {
    internal.JointNames->SetValue(static_cast<vtkIdType>(j), table.JointNames[j]);
  }
  internal.LengthUnit = vtkSmartPointer<vtkStringArray>::New();
  internal.LengthUnit->SetName("LengthUnit");
  internal.LengthUnit->InsertNextValue(table.LengthUnit);
  internal.Vertices = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType j = 0; j < static_cast<vtkIdType>(table.Joints()); ++j)
  {
    internal.Vertices->InsertNextCell(1, &j);
  }
  internal.Bones = nullptr;
  const auto bones = jitter::SkeletonBones(table.JointNames);
  if (this->ConnectSkeleton && !bones.empty())
  {
    internal.Bones = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& [from, to] : bones)
    {
      const vtkIdType ends[2] = { static_cast<vtkIdType>(from), static_cast<vtkIdType>(to) };
      internal.Bones->InsertNextCell(2, ends);
    }
  }
  for (const std::string& warning : table.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  internal.Loaded = true;

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), table.Times.data(),
    static_cast<int>(table.Times.size()));
  const double range[2] = { table.Times.front(), table.Times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkJointSequenceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (!internal.Loaded)
  {
    output->Initialize(); // RequestInformation has reported why
    return 1;
  }
  const jitter::JointTable& table = internal.Table;

  std::size_t step = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    step = jitter::StepAtTime(
      table.Times, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }

  const vtkIdType joints = static_cast<vtkIdType>(table.Joints());
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(joints);
  std::copy_n(
    table.Positions.data() + step * table.Joints() * 3, joints * 3, coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);

  output->SetPoints(points);
  output->SetVerts(internal.Vertices);
  if (internal.Bones)
  {
    output->SetLines(internal.Bones);
  }
  output->GetPointData()->AddArray(internal.JointNames);
  output->GetFieldData()->AddArray(internal.LengthUnit);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), table.Times[step]);
  return 1;
}

//------------------------------------------------------------------------------
void vtkJointSequenceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ConnectSkeleton: " << this->ConnectSkeleton << "\n";
  os << indent << "NumberOfPoses: " << this->GetNumberOfPoses() << "\n";
  os << indent << "NumberOfJoints: " << this->GetNumberOfJoints() << "\n";
}
