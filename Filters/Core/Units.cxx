// SPDX-License-Identifier: BSD-3-Clause
#include "Units.h"

#include <cctype>

namespace jitter
{

bool IsLengthUnitKey(const std::string& key)
{
  std::string normalized;
  for (const char c : key)
  {
    if (std::isalnum(static_cast<unsigned char>(c)))
    {
      normalized += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return normalized == "lengthunit" || normalized == "unit" || normalized == "units";
}

std::string CanonicalLengthUnit(const std::string& unit)
{
  std::string key;
  for (const char c : unit)
  {
    if (!std::isspace(static_cast<unsigned char>(c)))
    {
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  if (key == "m" || key == "meter" || key == "meters" || key == "metre" || key == "metres")
  {
    return "m";
  }
  if (key == "cm" || key == "centimeter" || key == "centimeters" || key == "centimetre" ||
      key == "centimetres")
  {
    return "cm";
  }
  if (key == "mm" || key == "millimeter" || key == "millimeters" || key == "millimetre" ||
      key == "millimetres")
  {
    return "mm";
  }
  return std::string();
}

double MetresPerUnit(const std::string& unit)
{
  const std::string canonical = CanonicalLengthUnit(unit);
  for (const LengthUnitInfo& entry : LengthUnitTable)
  {
    if (canonical == entry.Name)
    {
      return entry.MetresPerUnit;
    }
  }
  return 0.0;
}

const TimeUnitInfo* FindTimeUnit(const std::string& name)
{
  for (const TimeUnitInfo& entry : TimeUnitTable)
  {
    if (name == entry.Name)
    {
      return &entry;
    }
  }
  return nullptr;
}

const TimeUnitInfo& DetectTimeUnit(const double* times, std::size_t poses)
{
  const double step = poses > 1 ? times[1] - times[0] : 0.0;
  return step >= 1000.0 ? TimeUnitTable[3] : step >= 1.0 ? TimeUnitTable[1] : TimeUnitTable[0];
}

std::string ResolveLengthUnit(int choice, const std::string& dataUnit, double& metresPerUnit)
{
  if (choice < 0 || choice > static_cast<int>(NumberOfLengthUnits))
  {
    std::string choices = "0 (Auto)";
    for (std::size_t i = 0; i < NumberOfLengthUnits; ++i)
    {
      choices += (i + 1 == NumberOfLengthUnits ? " or " : ", ") + std::to_string(i + 1) + " (" +
                 LengthUnitTable[i].Label + ")";
    }
    return "LengthUnit must be " + choices + ", got " + std::to_string(choice);
  }
  if (choice > 0)
  {
    metresPerUnit = LengthUnitTable[choice - 1].MetresPerUnit;
    return std::string();
  }
  if (dataUnit.empty())
  {
    metresPerUnit = 1.0;
    return std::string();
  }
  metresPerUnit = MetresPerUnit(dataUnit);
  if (metresPerUnit == 0.0)
  {
    return "the input's LengthUnit field data is '" + dataUnit +
           "', not one of m, cm or mm; set LengthUnit explicitly";
  }
  return std::string();
}

} // namespace jitter
