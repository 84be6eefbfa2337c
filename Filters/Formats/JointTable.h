// SPDX-License-Identifier: BSD-3-Clause
#ifndef JointTable_h
#define JointTable_h

#include "Units.h" // the length units a table may be in, and the keys that give it

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace jitter
{

// How sure a Kinect was of a joint in a pose, with Kinect's own values.
enum class TrackingState : unsigned char
{
  NotTracked = 0,
  Inferred = 1,
  Tracked = 2
};

// A whole recording as a table: one row per pose, three columns per joint. This is what
// every format reads into and writes from, independent of any pipeline.
struct JointTable
{
  std::vector<std::string> JointNames;
  // One per pose: as the file has them, until ConvertTimes() (FormatRegistry.h) makes them
  // seconds; TimeUnit says which unit the file's are in.
  std::vector<double> Times;
  std::string TimeUnit = "s";    // a name of TimeUnitTable (Units.h)
  bool TimeUnitStated = false;   // whether the format states it (Qualisys, TRC: seconds)
  std::vector<double> Positions; // pose-major: [(pose * joints + joint) * 3 + axis]
  std::string LengthUnit = "m";  // "m", "cm" or "mm"
  // Kinect's tracking state of each sample, pose-major like Positions ([pose * joints +
  // joint]); empty when the recording has none (only Kinect frames do).
  std::vector<TrackingState> TrackingStates;
  // Metadata lines found before the header, in file order (the length unit among them).
  std::vector<std::pair<std::string, std::string>> Metadata;
  char Delimiter = '\t';
  // What the file was: "table", "qtm" (Qualisys TSV), "trc", "c3d", "json" (the toolbox's
  // JSON), "xlsx", "mat", or "frames" (a folder of one-pose files).
  std::string Format = "table";
  // The C3D file the recording was read from, whose analog data, parameters and events a
  // C3D written from it carries over; empty for every other source.
  std::string SourceFile;
  // Things worth telling the user that did not stop the reading, e.g. a header whose frame
  // count disagrees with the rows present.
  std::vector<std::string> Warnings;

  std::size_t Poses() const { return Times.size(); }
  std::size_t Joints() const { return JointNames.size(); }
};

// Widens the poses already in `table` from `before` joints to `joints`, the new ones missing
// (NaN; NotTracked where there are tracking states): for the formats whose poses each name
// their joints, when a joint first appears after the first pose.
void AddMissingJoints(JointTable& table, std::size_t before, std::size_t joints);

// Gives the metadata key `key` the value `text`. A key met again keeps its first place and
// takes the later value, as the toolbox's dictionary of metadata does, so that no table
// holds a key twice; returns false then, for the format to say where in a warning.
bool SetMetadata(JointTable& table, const std::string& key, std::string text);

} // namespace jitter

#endif
