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
  const char* Name;  // as the command line takes it, and the reference toolbox spells it
  const char* Label; // as ParaView and pvpython show it
  // Whether every corrected sample is estimated again, after detection, from all the
  // joint's remaining samples, and with which interpolant.
  bool Reinterpolates;
  Interpolant Kind;
};

inline constexpr MethodInfo MethodTable[] = {
  { Method::Default, "default", "Default", false, Interpolant::Linear },
  { Method::Linear, "linear", "Linear", true, Interpolant::Linear },
  { Method::Cubic, "cubic", "Cubic", true, Interpolant::CubicNotAKnot },
  { Method::Pchip, "pchip", "PCHIP", true, Interpolant::Pchip },
  { Method::Akima, "akima", "Akima", true, Interpolant::Akima },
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

// The entry named `name` (the command-line name, exactly), null when there is none.
const MethodInfo* FindMethod(std::string_view name);
const WindowUnitInfo* FindWindowUnit(std::string_view name);

// "Default (0), Linear (1), ..." for a message listing the valid values.
std::string MethodChoices();
std::string WindowUnitChoices();

} // namespace jitter

#endif
