// SPDX-License-Identifier: BSD-3-Clause
// What each ArtifactType label says of a sample, in one place for the correction, the
// re-interpolation, the filter's undo and every display of the labels.
#ifndef JitterLabels_h
#define JitterLabels_h

#include "JitterTypes.h"

#include <cstdint>

namespace jitter
{

// Twitch or jump: the sample was interpolated across an artifact. Such a sample is never
// detected against again, and is what a re-interpolation method estimates anew.
constexpr bool IsInterpolated(std::uint8_t label)
{
  return label == static_cast<std::uint8_t>(Label::Twitch) ||
         label == static_cast<std::uint8_t>(Label::Jump);
}

// The correction wrote a new value into the sample (interpolated or held): the samples
// to put back to have the input again.
constexpr bool IsChanged(std::uint8_t label)
{
  return IsInterpolated(label) || label == static_cast<std::uint8_t>(Label::Held);
}

// The label as users read it: "none", "twitch", "jump", "held" or "detected" (detected
// but left as it was).
constexpr const char* LabelName(Label label)
{
  switch (label)
  {
    case Label::Twitch:
      return "twitch";
    case Label::Jump:
      return "jump";
    case Label::Held:
      return "held";
    case Label::Detected:
      return "detected";
    case Label::None:
      break;
  }
  return "none";
}

// Every label, in value order, for tables and colour legends.
constexpr Label AllLabels[] = { Label::None, Label::Twitch, Label::Jump, Label::Held,
  Label::Detected };

} // namespace jitter

#endif
