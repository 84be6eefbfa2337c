// SPDX-License-Identifier: BSD-3-Clause
// Length units of the coordinates: the thresholds are in m/s whatever the data's unit, so
// the correction scales distances by the metres per unit named here.
#ifndef JitterUnits_h
#define JitterUnits_h

#include <cstddef>
#include <string>

namespace jitter
{

struct LengthUnitInfo
{
  const char* Name;  // canonical short name, as written in files and on the command line
  const char* Label; // ParaView
  double MetresPerUnit;
};

inline constexpr LengthUnitInfo LengthUnitTable[] = {
  { "m", "Meters", 1.0 },
  { "cm", "Centimeters", 0.01 },
  { "mm", "Millimeters", 0.001 },
};
inline constexpr std::size_t NumberOfLengthUnits =
  sizeof(LengthUnitTable) / sizeof(LengthUnitTable[0]);

// The canonical short name ("m", "cm", "mm") of a unit written as such or spelled out
// (metre, meters, centimetres, ...), any case, blanks ignored; empty otherwise.
std::string CanonicalLengthUnit(const std::string& unit);

// True for the metadata keys that give the length unit ("LengthUnit", "Length unit",
// "Units"), any case, blanks and punctuation ignored.
bool IsLengthUnitKey(const std::string& key);

// Metres per unit for the units CanonicalLengthUnit() knows; 0 for any other text.
double MetresPerUnit(const std::string& unit);

// Units of the timestamps a file may hold. Inside, time is always seconds: a timestamp in
// a unit is divided by the unit's count per second, as the reference toolbox does.
struct TimeUnitInfo
{
  const char* Name;  // as the command line takes it and the TimeUnit field data names it
  const char* Label; // ParaView
  double PerSecond;
};

inline constexpr TimeUnitInfo TimeUnitTable[] = {
  { "s", "Seconds", 1.0 },
  { "ms", "Milliseconds", 1e3 },
  { "us", "Microseconds", 1e6 },
  { "100ns", "100 Nanoseconds", 1e7 },
};
inline constexpr std::size_t NumberOfTimeUnits = sizeof(TimeUnitTable) / sizeof(TimeUnitTable[0]);

// The entry named `name` (exactly), null when there is none.
const TimeUnitInfo* FindTimeUnit(const std::string& name);

// The reference toolbox's "auto" rule, from the step between the first two timestamps as
// the file has them: 1000 or more is 100 ns ticks (Kinect), 1 or more milliseconds, less
// (or a single pose) seconds.
const TimeUnitInfo& DetectTimeUnit(const double* times, std::size_t poses);

// How a length unit is chosen: from the data (0, "auto"), or the table's entry choice - 1.
// Gives the metres per unit, or an error naming what is wrong: a choice out of range, or
// data whose unit is not known (`dataUnit` empty means the data names none: metres).
std::string ResolveLengthUnit(int choice, const std::string& dataUnit, double& metresPerUnit);

} // namespace jitter

#endif
