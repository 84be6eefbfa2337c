// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointSequenceWriter.h"

#include "JitterError.h"
#include "JointTable.h"
#include "JointTableWriter.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <memory>
#include <vector>

vtkStandardNewMacro(vtkJointSequenceWriter);

struct vtkJointSequenceWriter::Internals
{
  std::vector<double> Times; // the input's TIME_STEPS; empty for a single step
  std::size_t NextStep = 0;
  std::size_t Joints = 0;
  // Rows go to the file as the steps arrive; nothing replaces FileName before Commit().
  std::unique_ptr<jitter::TableFileWriter> File;
  std::vector<double> Row;

  void Reset()
  {
    this->NextStep = 0;
    this->Joints = 0;
    this->File.reset(); // removes an uncommitted temporary file
  }
};

//------------------------------------------------------------------------------
vtkJointSequenceWriter::vtkJointSequenceWriter()
  : Internal(new Internals)
{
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
    internal.Times.clear();
    vtkInformationDoubleVectorKey* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
    if (inInfo && inInfo->Has(key))
    {
      const double* steps = inInfo->Get(key);
      internal.Times.assign(steps, steps + inInfo->Length(key));
    }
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
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkJointSequenceWriter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector*)
{
  Internals& internal = *this->Internal;
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [&](const std::string& why, unsigned long code)
  {
    vtkErrorMacro(<< why);
    this->SetErrorCode(code);
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    internal.Reset();
    return 1;
  };
  if (!this->FileName || !*this->FileName)
  {
    return fail(
      "No FileName set: give the table (.tsv or .csv) to write.", vtkErrorCode::NoFileNameError);
  }
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  const std::size_t step = internal.NextStep;
  const std::size_t steps = std::max<std::size_t>(internal.Times.size(), 1);
  const vtkIdType points = input ? input->GetNumberOfPoints() : 0;
  try
  {
    if (step == 0)
    {
      if (points == 0)
      {
        return fail(std::string(this->FileName) + ": nothing to write, the input has no points",
          vtkErrorCode::UnknownError);
      }
      jitter::JointTable description;
      auto* names =
        vtkStringArray::SafeDownCast(input->GetPointData()->GetAbstractArray("JointName"));
      for (vtkIdType j = 0; j < points; ++j)
      {
        description.JointNames.push_back(names && j < names->GetNumberOfValues()
                                           ? names->GetValue(j)
                                           : "Joint" + std::to_string(j));
      }
      if (auto* unit =
            vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("LengthUnit")))
      {
        if (unit->GetNumberOfValues() > 0)
        {
          const std::string canonical = jitter::CanonicalLengthUnit(unit->GetValue(0));
          description.LengthUnit = canonical.empty() ? description.LengthUnit : canonical;
        }
      }
      internal.Joints = static_cast<std::size_t>(points);
      internal.File = std::make_unique<jitter::TableFileWriter>(this->FileName);
      internal.File->WriteHeader(description, jitter::DelimiterForPath(this->FileName));
    }
    else if (static_cast<std::size_t>(points) != internal.Joints)
    {
      return fail(std::string(this->FileName) + ": the number of points changes from " +
                    std::to_string(internal.Joints) + " to " + std::to_string(points) +
                    " at time step " + std::to_string(step),
        vtkErrorCode::UnknownError);
    }

    internal.Row.resize(internal.Joints * 3);
    vtkDataArray* coordinates = input->GetPoints()->GetData();
    for (vtkIdType p = 0; p < points; ++p)
    {
      coordinates->GetTuple(p, internal.Row.data() + 3 * p);
    }
    internal.File->WriteRow(internal.Times.empty() ? 0.0 : internal.Times[step],
      internal.Row.data(), internal.Row.size());

    if (++internal.NextStep < steps)
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      return 1;
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    internal.File->Commit();
  }
  catch (const jitter::Error& error)
  {
    return fail(error.what(), vtkErrorCode::CannotOpenFileError);
  }
  catch (const std::bad_alloc&)
  {
    return fail(std::string(this->FileName) + ": not enough memory to write the table",
      vtkErrorCode::OutOfDiskSpaceError);
  }
  internal.Reset();
  return 1;
}

//------------------------------------------------------------------------------
void vtkJointSequenceWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
