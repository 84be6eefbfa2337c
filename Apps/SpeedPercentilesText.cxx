// SPDX-License-Identifier: BSD-3-Clause
#include "SpeedPercentilesText.h"

#include "vtkAbstractArray.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <charconv>
#include <cmath>

namespace
{

void AppendNumber(std::string& text, const vtkVariant& value)
{
  if (!value.IsDouble())
  {
    text += std::to_string(value.ToLongLong());
    return;
  }
  const double number = value.ToDouble();
  if (std::isnan(number))
  {
    text += "nan";
    return;
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), number);
  text.append(buffer, result.ptr);
}

} // namespace

std::string SpeedPercentilesText(vtkTable* speeds)
{
  // The file's columns: the joint by name, then the table's own, in its order.
  static const char* const columns[] = { "Corrected", "MeasuredSteps", "Percentile50",
    "Percentile90", "Percentile99", "Percentile99_9", "Maximum", "VelocityThreshold",
    "StepsAboveThreshold" };
  std::string text = "Joint";
  for (const char* name : columns)
  {
    text += '\t';
    text += name;
  }
  text += '\n';
  auto* names = vtkStringArray::SafeDownCast(speeds->GetColumnByName("JointName"));
  for (vtkIdType r = 0; names && r < speeds->GetNumberOfRows(); ++r)
  {
    text += names->GetValue(r);
    for (const char* name : columns)
    {
      text += '\t';
      vtkAbstractArray* column = speeds->GetColumnByName(name);
      if (column)
      {
        AppendNumber(text, column->GetVariantValue(r));
      }
    }
    text += '\n';
  }
  return text;
}
