// SPDX-License-Identifier: BSD-3-Clause
#include "Speeds.h"

#include "PositionLayout.h"

#include <limits>

namespace jitter
{

void ComputeSpeeds(const double* times, std::size_t joints, const double* positions,
  const std::uint8_t* missing, double metresPerUnit, std::size_t pose, double* speeds)
{
  ComputeSpeeds(
    times, PositionLayout(pose + 1, joints), positions, missing, metresPerUnit, pose, speeds);
}

void ComputeSpeeds(const double* times, const PositionLayout& layout, const double* positions,
  const std::uint8_t* missing, double metresPerUnit, std::size_t pose, double* speeds)
{
  const std::size_t joints = layout.Joints();
  const std::size_t first = pose * joints;
  for (std::size_t j = 0; j < joints; ++j)
  {
    const std::size_t i = first + j;
    if (missing[i])
    {
      speeds[j] = std::numeric_limits<double>::quiet_NaN();
    }
    else if (pose == 0 || missing[i - joints])
    {
      speeds[j] = 0.0;
    }
    else
    {
      speeds[j] =
        metresPerUnit *
        Distance(positions + layout.Offset(pose - 1, j), positions + layout.Offset(pose, j)) /
        (times[pose] - times[pose - 1]);
    }
  }
}

} // namespace jitter
