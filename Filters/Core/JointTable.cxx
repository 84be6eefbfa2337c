// SPDX-License-Identifier: BSD-3-Clause
#include "JointTable.h"

#include <algorithm>
#include <cctype>

namespace jitter
{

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

double MetresPerUnit(const std::string& unit)
{
  const std::string canonical = CanonicalLengthUnit(unit);
  if (canonical == "m")
  {
    return 1.0;
  }
  if (canonical == "cm")
  {
    return 0.01;
  }
  if (canonical == "mm")
  {
    return 0.001;
  }
  return 0.0;
}

} // namespace jitter
