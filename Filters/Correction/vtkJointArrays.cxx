// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointArrays.h"

#include "Units.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>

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

std::string vtkJointArrays::MetadataArrayName(const std::string& key)
{
  if (jitter::IsLengthUnitKey(key))
  {
    return LengthUnit;
  }
  bool taken = key.empty();
  for (const char* own : { JointName, ArtifactType, Speed, Missing, LengthUnit, TimeUnit,
         SourceFile, NumberOfTwitches, NumberOfJumps, NumberOfCorrectedPoints, MetadataKeys })
  {
    taken = taken || key == own;
  }
  // VTK's legacy format, which ParaView uses to move data between processes, reads a
  // field array whose name starts with "metadata" (any case) as its own METADATA keyword.
  std::string lower;
  for (const char c : key.substr(0, 8))
  {
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  taken = taken || lower == "metadata" || key.rfind(EscapedKeyPrefix, 0) == 0;
  return taken ? EscapedKeyPrefix + key : key;
}

std::vector<std::pair<std::string, std::string>> vtkJointArrays::Metadata(vtkDataObject* data)
{
  auto* keys =
    data ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(MetadataKeys))
         : nullptr;
  std::vector<std::pair<std::string, std::string>> metadata;
  for (vtkIdType k = 0; keys && k < keys->GetNumberOfValues(); ++k)
  {
    const std::string key = keys->GetValue(k);
    metadata.emplace_back(key, FieldText(data, MetadataArrayName(key).c_str()));
  }
  return metadata;
}

std::vector<vtkSmartPointer<vtkStringArray>> vtkJointArrays::MetadataArrays(
  const std::vector<std::pair<std::string, std::string>>& metadata)
{
  std::vector<vtkSmartPointer<vtkStringArray>> arrays;
  if (metadata.empty())
  {
    return arrays;
  }
  auto keys = vtkSmartPointer<vtkStringArray>::New();
  keys->SetName(MetadataKeys);
  arrays.push_back(keys);
  for (const auto& [key, value] : metadata)
  {
    keys->InsertNextValue(key);
    const std::string name = MetadataArrayName(key);
    if (name != LengthUnit)
    {
      arrays.push_back(TextArray(name, value));
    }
  }
  return arrays;
}

vtkSmartPointer<vtkStringArray> vtkJointArrays::TextArray(
  const std::string& name, const std::string& value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name.c_str());
  array->InsertNextValue(value);
  return array;
}

//------------------------------------------------------------------------------
void vtkJointArrays::PointsAsDoubles(vtkPointSet* data, double* xyz)
{
  vtkPoints* points = data->GetPoints();
  const vtkIdType count = points ? points->GetNumberOfPoints() : 0;
  if (count == 0)
  {
    return;
  }
  // Doubles and floats, the points' usual kinds, without a virtual call per point.
  vtkDataArray* coordinates = points->GetData();
  if (auto* doubles = vtkDoubleArray::SafeDownCast(coordinates))
  {
    std::copy_n(doubles->GetPointer(0), 3 * count, xyz);
  }
  else if (auto* floats = vtkFloatArray::SafeDownCast(coordinates))
  {
    std::copy_n(floats->GetPointer(0), 3 * count, xyz);
  }
  else
  {
    for (vtkIdType p = 0; p < count; ++p)
    {
      coordinates->GetTuple(p, xyz + 3 * p);
    }
  }
}
