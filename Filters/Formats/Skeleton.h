// SPDX-License-Identifier: BSD-3-Clause
#ifndef Skeleton_h
#define Skeleton_h

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace jitter
{

// The bones to draw between the joints of a recording whose joint names all belong to a
// known skeleton (Kinect v2's 25 joints, any subset of at least two, names in any case).
// Each joint is joined to its nearest ancestor present in the recording, so a subset still
// draws a connected stick figure. Empty when the names are not a known skeleton.
std::vector<std::pair<std::size_t, std::size_t>> SkeletonBones(
  const std::vector<std::string>& jointNames);

} // namespace jitter

#endif
