// SPDX-License-Identifier: BSD-3-Clause
// The text of the toolbox's JSON layout, shared by the JSON format (ToolboxJson.cxx) and
// the frame folders, whose JSON frames are its poses one per file.
#ifndef JitterJsonLayout_h
#define JitterJsonLayout_h

#include "JointTable.h"

#include <string>
#include <vector>

namespace jitter
{
namespace detail
{

// One pose: {"Bodies": [{"Joints": [{"JointType": ..., "Position": {"X": x, "Y": y,
// "Z": z}}, ...]}], "Timestamp": t}, a missing coordinate as null, with each joint's
// "TrackingState" when `states` is given. `quotedNames` are the joint names as JSON strings.
void AppendJsonPose(std::string& out, const std::vector<std::string>& quotedNames, double time,
  const double* coordinates, const TrackingState* states);

// The metadata as JSON object members, each followed by ", ": the values as the toolbox
// holds them (MetadataValue.h), and the length unit when not metres and not among them.
std::string JsonMetadataMembers(const JointTable& description);

} // namespace detail
} // namespace jitter

#endif
