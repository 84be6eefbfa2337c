// SPDX-License-Identifier: BSD-3-Clause
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointArrays.h"
#include "vtkJointSequenceReader.h"

#include "TimeSteps.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>

namespace jitter_testing
{

vtkStandardNewMacro(CountingJointSource);

CountingJointSource::CountingJointSource()
{
  this->SetNumberOfInputPorts(0);
}

int CountingJointSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!this->Times.empty())
  {
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), this->Times.data(),
      static_cast<int>(this->Times.size()));
    const double range[2] = { this->Times.front(), this->Times.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int CountingJointSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  ++this->Executions;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  std::size_t step = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) && !this->Times.empty())
  {
    step = jitter::StepAtTime(
      this->Times, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->Times[step]);
  }
  const vtkIdType joints =
    static_cast<vtkIdType>(this->Joints) - (step == this->DropPointAtStep ? 1 : 0);
  vtkNew<vtkPoints> points;
  points->SetDataType(this->FloatPoints ? VTK_FLOAT : VTK_DOUBLE);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkStringArray> names;
  names->SetName("JointName");
  vtkNew<vtkDoubleArray> stepValues;
  stepValues->SetName("StepValue");
  for (vtkIdType j = 0; j < joints; ++j)
  {
    const double* xyz =
      this->Positions.data() + (step * this->Joints + static_cast<std::size_t>(j)) * 3;
    points->InsertNextPoint(xyz);
    verts->InsertNextCell(1, &j);
    names->InsertNextValue("Joint" + std::to_string(j));
    stepValues->InsertNextValue(static_cast<double>(step * 100 + static_cast<std::size_t>(j)));
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(names);
  if (this->VaryingPointArray)
  {
    output->GetPointData()->AddArray(stepValues);
  }
  if (!this->LengthUnit.empty())
  {
    vtkNew<vtkStringArray> unit;
    unit->SetName("LengthUnit");
    unit->InsertNextValue(this->LengthUnit);
    output->GetFieldData()->AddArray(unit);
  }
  return 1;
}

CorrectedFile CorrectFile(const std::string& path, const GoldenCase& c)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  CorrectedFile result;
  if (!ConfigureForCase(filter, c))
  {
    return result;
  }
  reader->UpdateInformation();
  result.Times = vtkJointArrays::TimeSteps(reader->GetOutputInformation(0));
  for (const double t : result.Times)
  {
    filter->UpdateTimeStep(t);
    vtkPolyData* output = filter->GetOutput();
    for (vtkIdType j = 0; j < output->GetNumberOfPoints(); ++j)
    {
      double xyz[3];
      output->GetPoint(j, xyz);
      result.Positions.insert(result.Positions.end(), xyz, xyz + 3);
    }
    vtkFieldData* fd = output->GetFieldData();
    auto count = [fd](const char* name) -> vtkIdType
    {
      auto* array = vtkIdTypeArray::SafeDownCast(fd->GetArray(name));
      return array ? array->GetValue(0) : -1;
    };
    result.Jumps = count("NumberOfJumps");
    result.Twitches = count("NumberOfTwitches");
    result.Points = count("NumberOfCorrectedPoints");
  }
  return result;
}

bool ConfigureForCase(vtkAlgorithm* algorithm, const GoldenCase& c)
{
  auto* filter = vtkJitterCorrectionFilter::SafeDownCast(algorithm);
  if (!filter)
  {
    return false;
  }
  filter->SetVelocityThreshold(c.VelocityThreshold);
  filter->SetWindow(c.Window);
  filter->SetWindowUnit(c.WindowUnit == "poses" ? vtkJitterCorrectionFilter::POSES
                        : c.WindowUnit == "s"   ? vtkJitterCorrectionFilter::SECONDS
                                                : vtkJitterCorrectionFilter::MILLISECONDS);
  const char* const methods[] = { "default", "linear", "cubic", "pchip", "akima",
    "interp1d_nearest", "interp1d_nearest-up", "interp1d_previous", "interp1d_next",
    "interp1d_zero", "interp1d_slinear", "interp1d_quadratic" };
  const std::string method = c.Method == "interp1d_linear"  ? "linear"
                             : c.Method == "interp1d_cubic" ? "cubic"
                                                            : c.Method;
  for (int m = 0; m < 12; ++m)
  {
    if (method == methods[m])
    {
      filter->SetInterpolationMethod(m);
      return true;
    }
  }
  return false;
}

void MessageObserver::Execute(vtkObject*, unsigned long event, void* data)
{
  const std::string text = data ? static_cast<const char*>(data) : "";
  (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
}

std::string MessageObserver::AllErrors() const
{
  std::string all;
  for (const auto& e : this->Errors)
  {
    all += e + "\n";
  }
  return all;
}

} // namespace jitter_testing
