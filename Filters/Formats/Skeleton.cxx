// SPDX-License-Identifier: BSD-3-Clause
#include "Skeleton.h"

#include <cctype>
#include <map>

namespace jitter
{
namespace
{

struct Joint
{
  const char* Name;
  const char* Parent; // nullptr for the root
};

// Kinect v2 (Kinect for Windows SDK 2.0) joints, each with its parent towards SpineBase.
const Joint KinectV2[] = {
  { "SpineBase", nullptr },
  { "SpineMid", "SpineBase" },
  { "SpineShoulder", "SpineMid" },
  { "Neck", "SpineShoulder" },
  { "Head", "Neck" },
  { "ShoulderLeft", "SpineShoulder" },
  { "ElbowLeft", "ShoulderLeft" },
  { "WristLeft", "ElbowLeft" },
  { "HandLeft", "WristLeft" },
  { "HandTipLeft", "HandLeft" },
  { "ThumbLeft", "WristLeft" },
  { "ShoulderRight", "SpineShoulder" },
  { "ElbowRight", "ShoulderRight" },
  { "WristRight", "ElbowRight" },
  { "HandRight", "WristRight" },
  { "HandTipRight", "HandRight" },
  { "ThumbRight", "WristRight" },
  { "HipLeft", "SpineBase" },
  { "KneeLeft", "HipLeft" },
  { "AnkleLeft", "KneeLeft" },
  { "FootLeft", "AnkleLeft" },
  { "HipRight", "SpineBase" },
  { "KneeRight", "HipRight" },
  { "AnkleRight", "KneeRight" },
  { "FootRight", "AnkleRight" },
};

std::string Key(const std::string& name)
{
  std::string key;
  for (const char c : name)
  {
    if (std::isalnum(static_cast<unsigned char>(c)))
    {
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return key;
}

} // namespace

std::vector<std::pair<std::size_t, std::size_t>> SkeletonBones(
  const std::vector<std::string>& jointNames)
{
  std::map<std::string, const char*> parents;
  for (const Joint& joint : KinectV2)
  {
    parents[Key(joint.Name)] = joint.Parent;
  }
  std::map<std::string, std::size_t> present;
  for (std::size_t j = 0; j < jointNames.size(); ++j)
  {
    const std::string key = Key(jointNames[j]);
    if (!parents.count(key) || !present.emplace(key, j).second)
    {
      return {}; // a name outside the skeleton (or twice): not this skeleton
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> bones;
  if (present.size() < 2)
  {
    return bones;
  }
  for (std::size_t j = 0; j < jointNames.size(); ++j)
  {
    for (const char* parent = parents[Key(jointNames[j])]; parent; parent = parents[Key(parent)])
    {
      const auto found = present.find(Key(parent));
      if (found != present.end())
      {
        bones.emplace_back(found->second, j);
        break;
      }
    }
  }
  return bones;
}

} // namespace jitter
