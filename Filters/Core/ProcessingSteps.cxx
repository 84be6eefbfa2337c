// SPDX-License-Identifier: BSD-3-Clause
#include "ProcessingSteps.h"

#include "JitterError.h"
#include "Methods.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace jitter
{
namespace
{

std::string_view TrimBlanks(std::string_view text)
{
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos)
  {
    return {};
  }
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

const char* PythonBool(bool value)
{
  return value ? "True" : "False";
}

} // namespace

std::string PythonFloat(double value)
{
  // The shortest round-trip digits in scientific form, "d.ddde±XX", rearranged the way
  // Python's repr lays them out.
  char buffer[64];
  const auto written =
    std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::scientific);
  const std::string_view text(buffer, static_cast<std::size_t>(written.ptr - buffer));
  const std::size_t e = text.find('e');
  std::string_view mantissa = text.substr(0, e);
  const int exponent = std::atoi(std::string(text.substr(e + 1)).c_str());
  std::string sign;
  if (!mantissa.empty() && mantissa.front() == '-')
  {
    sign = "-";
    mantissa.remove_prefix(1);
  }
  std::string digits;
  for (char c : mantissa)
  {
    if (c != '.')
    {
      digits += c;
    }
  }
  if (exponent < -4 || exponent >= 16)
  {
    std::string out = sign + digits.substr(0, 1);
    if (digits.size() > 1)
    {
      out += '.';
      out += digits.substr(1);
    }
    const int magnitude = std::abs(exponent);
    out += exponent < 0 ? "e-" : "e+";
    if (magnitude < 10)
    {
      out += '0';
    }
    return out + std::to_string(magnitude);
  }
  if (exponent < 0)
  {
    return sign + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  }
  const auto whole = static_cast<std::size_t>(exponent) + 1;
  if (digits.size() <= whole)
  {
    return sign + digits + std::string(whole - digits.size(), '0') + ".0";
  }
  return sign + digits.substr(0, whole) + "." + digits.substr(whole);
}

std::string CorrectionStep(const Parameters& parameters)
{
  std::string window;
  std::string unit;
  switch (parameters.Unit)
  {
    case WindowUnit::Poses:
      // A whole number of poses, written as the int the toolbox was given.
      window = std::to_string(static_cast<long long>(std::llround(parameters.Window)));
      unit = "poses";
      break;
    case WindowUnit::Seconds:
      window = PythonFloat(parameters.Window);
      unit = "s";
      break;
    case WindowUnit::Milliseconds:
      window = PythonFloat(parameters.Window / 1000.0);
      unit = "s";
      break;
  }
  const MethodInfo* method = FindMethod(parameters.InterpolationMethod);
  return std::string("{'processing_type': 'correct_jitter', 'velocity_threshold': ") +
         PythonFloat(parameters.VelocityThreshold) + ", 'window': " + window +
         ", 'window_unit': '" + unit + "', 'method': '" + (method ? method->Name : "default") +
         "', 'correct_twitches': " + PythonBool(parameters.CorrectTwitches) +
         ", 'correct_jumps': " + PythonBool(parameters.CorrectJumps) + "}";
}

std::string AppendProcessingStep(const std::string& steps, const std::string& entry)
{
  const std::string_view list = TrimBlanks(steps);
  if (list.empty())
  {
    return "[" + entry + "]";
  }
  if (list.size() < 2 || list.front() != '[' || list.back() != ']')
  {
    throw Error("processing_steps is not a list: expected '[...]', found '" + steps + "'");
  }
  const std::string_view inside = TrimBlanks(list.substr(1, list.size() - 2));
  if (inside.empty())
  {
    return "[" + entry + "]";
  }
  // Python's own spelling of a list: items joined by ", ".
  return "[" + std::string(inside) + ", " + entry + "]";
}

} // namespace jitter
