// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointArrays.h"

#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

std::vector<double> vtkJointArrays::TimeSteps(vtkInformation* info)
{
  vtkInformationDoubleVectorKey* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (!info || !info->Has(key))
  {
    return {};
  }
  const double* steps = info->Get(key);
  return std::vector<double>(steps, steps + info->Length(key));
}

std::vector<std::string> vtkJointArrays::JointNames(vtkDataSet* data)
{
  const vtkIdType points = data ? data->GetNumberOfPoints() : 0;
  auto* names = data
                  ? vtkStringArray::SafeDownCast(data->GetPointData()->GetAbstractArray(JointName))
                  : nullptr;
  std::vector<std::string> result;
  result.reserve(static_cast<std::size_t>(points));
  for (vtkIdType j = 0; j < points; ++j)
  {
    result.push_back(names && j < names->GetNumberOfValues() ? names->GetValue(j) : std::string());
  }
  return result;
}

void vtkJointArrays::NameUnnamedJoints(std::vector<std::string>& names, vtkIdType first)
{
  for (std::size_t j = 0; j < names.size(); ++j)
  {
    if (names[j].empty())
    {
      names[j] = "Joint" + std::to_string(first + static_cast<vtkIdType>(j));
    }
  }
}

std::string vtkJointArrays::LengthUnitOf(vtkDataObject* data)
{
  return FieldText(data, LengthUnit);
}

std::string vtkJointArrays::FieldText(vtkDataObject* data, const char* name)
{
  auto* array =
    data ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name)) : nullptr;
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}
