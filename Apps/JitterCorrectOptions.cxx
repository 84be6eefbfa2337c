// SPDX-License-Identifier: BSD-3-Clause
#include "JitterCorrectOptions.h"

#include "Methods.h"
#include "Units.h"

#include <charconv>
#include <cmath>

namespace
{

bool ParseDouble(const std::string& text, double& value)
{
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+')
  {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  return begin != end && result.ec == std::errc() && result.ptr == end;
}

// Index of `text` in `choices`, or -1.
int Choose(const std::string& text, const std::vector<std::string>& choices)
{
  for (std::size_t i = 0; i < choices.size(); ++i)
  {
    if (choices[i] == text)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::string Join(const std::vector<std::string>& choices)
{
  std::string all;
  for (const auto& choice : choices)
  {
    all += (all.empty() ? "" : "|") + choice;
  }
  return all;
}

// The names the options take, from the core's tables, in the order of their values: the
// index of a name is the value of the filter's property.
template<typename Entry, std::size_t N>
std::vector<std::string> Names(const Entry (&table)[N], std::vector<std::string> before = {})
{
  for (const Entry& entry : table)
  {
    before.push_back(entry.Name);
  }
  return before;
}

const std::vector<std::string>& WindowUnitNames()
{
  static const std::vector<std::string> names = Names(jitter::WindowUnitTable);
  return names;
}

// The methods by their short names: the interp1d kinds without the prefix (the command
// line takes both spellings, FindMethod()).
const std::vector<std::string>& MethodNames()
{
  static const std::vector<std::string> names = []
  {
    std::vector<std::string> all;
    for (const jitter::MethodInfo& entry : jitter::MethodTable)
    {
      const std::string name = entry.Name;
      all.push_back(name.rfind("interp1d_", 0) == 0 && entry.Alias ? entry.Alias : name);
    }
    return all;
  }();
  return names;
}

// Part of the method names, for lines of the help text.
std::string JoinMethods(std::size_t begin, std::size_t end)
{
  const std::vector<std::string>& all = MethodNames();
  return Join(std::vector<std::string>(all.begin() + begin, all.begin() + end));
}

const std::vector<std::string>& TimeUnitNames()
{
  static const std::vector<std::string> names = Names(jitter::TimeUnitTable, { "auto" });
  return names;
}

const std::vector<std::string>& LengthUnitNames()
{
  static const std::vector<std::string> names = Names(jitter::LengthUnitTable, { "auto" });
  return names;
}

} // namespace

std::string JitterCorrectUsage()
{
  return "usage: jitter-correct INPUT OUTPUT [options]\n"
         "\n"
         "Corrects twitches and jumps in a recording: a joint table (one row per pose:\n"
         "Timestamp, then <Joint>_X <Joint>_Y <Joint>_Z per joint; tab or comma separated),\n"
         "a Qualisys TSV, a TRC, a C3D, the reference toolbox's JSON, XLSX or MAT, or a\n"
         "folder of Kinect frames (a directory, or a pattern such as 'take/*.json'), told\n"
         "apart by their content. Writes the corrected recording to OUTPUT in the format its\n"
         "name says: .csv (comma separated) or any other name (tab separated) for a table,\n"
         ".c3d (a C3D input with only the corrected samples changed), .json, .xlsx, .mat;\n"
         "a directory, a name ending in '/' or a pattern ('out/frame_*.json') gets one\n"
         "JSON frame per pose.\n"
         "OUTPUT is replaced only once it is completely written.\n"
         "\n"
         "options:\n"
         "  --threshold V          velocity threshold in m/s, > 0 (default 1)\n"
         "  --window W             window, in the window unit (default 5)\n"
         "  --window-unit U        " +
         Join(WindowUnitNames()) +
         " (default poses)\n"
         "  --method M             how corrected poses are estimated: default (the straight\n"
         "                         line across the artifact), or one of these, which\n"
         "                         re-estimate every corrected pose from all the joint's\n"
         "                         remaining poses: " +
         JoinMethods(1, 5) + "|\n                         " + JoinMethods(5, MethodNames().size()) +
         "\n"
         "                         (or interp1d_<kind>, as the reference toolbox spells them)\n"
         "  --no-twitches          leave twitches as they are (labelled, not corrected)\n"
         "  --no-jumps             leave jumps as they are (labelled, not corrected)\n"
         "  --length-unit U        " +
         Join(LengthUnitNames()) +
         ": unit of the coordinates (default auto: the\n"
         "                         file's LengthUnit metadata line, else m)\n"
         "  --time-unit U          " +
         Join(TimeUnitNames()) +
         ": unit of the timestamps (default auto: seconds\n"
         "                         for Qualisys and TRC; for tables, from the first step:\n"
         "                         1000 or more is 100 ns ticks, 1 or more ms, less s)\n"
         "  --zeros-missing        a joint at (0, 0, 0) is missing, like a NaN coordinate\n"
         "  --joints A,B,C         correct only these joints; the others pass through\n"
         "                         unchanged (default: every joint)\n"
         "  --joint-threshold NAME=V  the velocity threshold of joint NAME, in m/s\n"
         "  --joint-window NAME=W  the window of joint NAME, in the window unit\n"
         "                         (both repeatable; a joint given again takes the later value)\n"
         "  --joint-parameters FILE  a table of columns Joint, VelocityThreshold, Window (tab\n"
         "                         or comma separated; an empty cell is the global value)\n"
         "  --speed-percentiles FILE  also write each joint's input speeds (50th, 90th,\n"
         "                         99th, 99.9th percentile, maximum, in m/s) and the steps\n"
         "                         above its threshold, as a table ('-': print it); its\n"
         "                         Joint and VelocityThreshold columns, edited, are a\n"
         "                         --joint-parameters file\n"
         "  --quiet                print nothing on success, and no progress\n"
         "  --progress             show the stage and how far it is on stderr from the start,\n"
         "                         a line per tenth when stderr is not a terminal (by default:\n"
         "                         on a terminal only, once the work has taken a second)\n"
         "  --help                 print this help\n"
         "  --version              print the version\n"
         "\n"
         "On success prints one line:\n"
         "  jumps=N twitches=N corrected_points=N poses=T joints=J\n"
         "and exits 0. On error prints 'error: ...' on stderr, exits 1 (2 for a bad command\n"
         "line) and leaves no OUTPUT file behind.\n";
}

std::string ParseJitterCorrectOptions(
  const std::vector<std::string>& arguments, JitterCorrectOptions& options)
{
  const std::vector<std::string>& windowUnits = WindowUnitNames();
  const std::vector<std::string>& lengthUnits = LengthUnitNames();
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < arguments.size(); ++i)
  {
    const std::string& argument = arguments[i];
    auto value = [&](std::string& out) -> std::string
    {
      if (i + 1 >= arguments.size())
      {
        return argument + " needs a value";
      }
      out = arguments[++i];
      return "";
    };
    std::string text;
    std::string why;
    if (argument == "--help" || argument == "-h")
    {
      options.Help = true;
    }
    else if (argument == "--version")
    {
      options.Version = true;
    }
    else if (argument == "--quiet" || argument == "-q")
    {
      options.Quiet = true;
    }
    else if (argument == "--progress")
    {
      options.Progress = true;
    }
    else if (argument == "--no-twitches")
    {
      options.CorrectTwitches = false;
    }
    else if (argument == "--no-jumps")
    {
      options.CorrectJumps = false;
    }
    else if (argument == "--zeros-missing")
    {
      options.ZerosMissing = true;
    }
    else if (argument == "--threshold" || argument == "--window")
    {
      if (!(why = value(text)).empty())
      {
        return why;
      }
      double number = 0.0;
      if (!ParseDouble(text, number) || !std::isfinite(number))
      {
        return argument + " expects a number, got '" + text + "'";
      }
      (argument == "--threshold" ? options.Threshold : options.Window) = number;
    }
    else if (argument == "--method")
    {
      if (!(why = value(text)).empty())
      {
        return why;
      }
      const jitter::MethodInfo* method = jitter::FindMethod(text);
      if (!method)
      {
        return argument + " expects " + Join(MethodNames()) + " (or interp1d_<kind>), got '" +
               text + "'";
      }
      options.Method = static_cast<int>(method->Value);
    }
    else if (argument == "--window-unit" || argument == "--length-unit" ||
             argument == "--time-unit")
    {
      if (!(why = value(text)).empty())
      {
        return why;
      }
      const auto& choices = argument == "--window-unit" ? windowUnits
                            : argument == "--time-unit" ? TimeUnitNames()
                                                        : lengthUnits;
      const int index = Choose(text, choices);
      if (index < 0)
      {
        return argument + " expects " + Join(choices) + ", got '" + text + "'";
      }
      (argument == "--window-unit"  ? options.WindowUnit
        : argument == "--time-unit" ? options.TimeUnit
                                    : options.LengthUnit) = index;
    }
    else if (argument == "--joints")
    {
      if (!(why = value(text)).empty())
      {
        return why;
      }
      std::size_t start = 0;
      while (true)
      {
        const std::size_t comma = text.find(',', start);
        const std::string name =
          text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (name.empty())
        {
          return argument + " expects joint names separated by commas, got '" + text + "'";
        }
        options.Joints.push_back(name);
        if (comma == std::string::npos)
        {
          break;
        }
        start = comma + 1;
      }
    }
    else if (argument == "--joint-threshold" || argument == "--joint-window")
    {
      if (!(why = value(text)).empty())
      {
        return why;
      }
      const std::size_t equals = text.rfind('=');
      double number = 0.0;
      if (equals == std::string::npos || equals == 0 ||
          !ParseDouble(text.substr(equals + 1), number) || !std::isfinite(number))
      {
        return argument + " expects NAME=VALUE with VALUE a number, got '" + text + "'";
      }
      const std::string name = text.substr(0, equals);
      const std::string given = text.substr(equals + 1);
      options.JointValues.push_back(argument == "--joint-threshold"
                                      ? std::vector<std::string>{ name, given, "" }
                                      : std::vector<std::string>{ name, "", given });
    }
    else if (argument == "--joint-parameters" || argument == "--speed-percentiles")
    {
      if (!(why = value(argument == "--joint-parameters" ? options.JointParametersFile
                                                         : options.SpeedPercentiles))
             .empty())
      {
        return why;
      }
    }
    else if (argument.size() > 1 && argument[0] == '-')
    {
      return "unknown option '" + argument + "' (see --help)";
    }
    else
    {
      positional.push_back(argument);
    }
  }
  if (options.Help || options.Version)
  {
    return "";
  }
  if (positional.size() != 2)
  {
    return "expected INPUT and OUTPUT, got " + std::to_string(positional.size()) +
           " file argument" + (positional.size() == 1 ? "" : "s") + " (see --help)";
  }
  options.Input = positional[0];
  options.Output = positional[1];
  return "";
}
