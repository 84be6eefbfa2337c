// SPDX-License-Identifier: BSD-3-Clause
// The one table of the interpolation methods and of the window units: their values, the
// names the command line, pvpython and the messages use, and how each method estimates
// the corrected samples. Everything that lists or names a method reads it from here.
#ifndef JitterMethods_h
#define JitterMethods_h

#include "Interpolants.h"
#include "JitterTypes.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace jitter
{

struct MethodInfo
{
  Method Value;
  const char* Name;  // as the reference toolbox spells it; the command line takes it
  const char* Alias; // another name the command line takes, or null
  const char* Label; // as ParaView and pvpython show it
  // Whether every corrected sample is estimated again, after detection, from all the
  // joint's remaining samples, and with which interpolant.
  bool Reinterpolates;
  Interpolant Kind;
};

// The toolbox's interp1d_linear and interp1d_cubic give linear's and cubic's results
// (within 1e-15 m on the reference cases): they are those methods' aliases.
inline constexpr MethodInfo MethodTable[] = {
  { Method::Default, "default", nullptr, "Default", false, Interpolant::Linear },
  { Method::Linear, "linear", "interp1d_linear", "Linear", true, Interpolant::Linear },
  { Method::Cubic, "cubic", "interp1d_cubic", "Cubic", true, Interpolant::CubicNotAKnot },
  { Method::Pchip, "pchip", nullptr, "PCHIP", true, Interpolant::Pchip },
  { Method::Akima, "akima", nullptr, "Akima", true, Interpolant::Akima },
  { Method::Nearest, "interp1d_nearest", "nearest", "Nearest", true, Interpolant::Nearest },
  { Method::NearestUp, "interp1d_nearest-up", "nearest-up", "Nearest Up", true,
    Interpolant::NearestUp },
  { Method::Previous, "interp1d_previous", "previous", "Previous", true, Interpolant::Previous },
  { Method::Next, "interp1d_next", "next", "Next", true, Interpolant::Next },
  { Method::Zero, "interp1d_zero", "zero", "Zero", true, Interpolant::Zero },
  { Method::SLinear, "interp1d_slinear", "slinear", "SLinear", true, Interpolant::SLinear },
  { Method::Quadratic, "interp1d_quadratic", "quadratic", "Quadratic", true,
    Interpolant::Quadratic },
};
inline constexpr std::size_t NumberOfMethods = sizeof(MethodTable) / sizeof(MethodTable[0]);

struct WindowUnitInfo
{
  WindowUnit Value;
  const char* Name;  // command line
  const char* Label; // ParaView
};

inline constexpr WindowUnitInfo WindowUnitTable[] = {
  { WindowUnit::Poses, "poses", "Poses" },
  { WindowUnit::Seconds, "s", "Seconds" },
  { WindowUnit::Milliseconds, "ms", "Milliseconds" },
};
inline constexpr std::size_t NumberOfWindowUnits =
  sizeof(WindowUnitTable) / sizeof(WindowUnitTable[0]);

// The entry of a method or unit, null for a value outside the table.
const MethodInfo* FindMethod(Method method);
const WindowUnitInfo* FindWindowUnit(WindowUnit unit);

// The entry named `name` (its name or its alias, exactly), null when there is none.
const MethodInfo* FindMethod(std::string_view name);
const WindowUnitInfo* FindWindowUnit(std::string_view name);

// "Default (0), Linear (1), ..." for a message listing the valid values.
std::string MethodChoices();
std::string WindowUnitChoices();

} // namespace jitter

#endif
