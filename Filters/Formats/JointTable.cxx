// SPDX-License-Identifier: BSD-3-Clause
#include "JointTable.h"

#include <algorithm>
#include <limits>

namespace jitter
{

void AddMissingJoints(JointTable& table, std::size_t before, std::size_t joints)
{
  const std::size_t poses = table.Poses();
  std::vector<double> positions(poses * 3 * joints, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t p = 0; p < poses; ++p)
  {
    std::copy_n(
      table.Positions.data() + p * 3 * before, 3 * before, positions.data() + p * 3 * joints);
  }
  table.Positions = std::move(positions);
  if (!table.TrackingStates.empty())
  {
    std::vector<TrackingState> states(poses * joints, TrackingState::NotTracked);
    for (std::size_t p = 0; p < poses; ++p)
    {
      std::copy_n(table.TrackingStates.data() + p * before, before, states.data() + p * joints);
    }
    table.TrackingStates = std::move(states);
  }
}

bool SetMetadata(JointTable& table, const std::string& key, std::string text)
{
  const auto known = std::find_if(table.Metadata.begin(), table.Metadata.end(),
    [&key](const auto& entry) { return entry.first == key; });
  if (known == table.Metadata.end())
  {
    table.Metadata.emplace_back(key, std::move(text));
    return true;
  }
  known->second = std::move(text);
  return false;
}

} // namespace jitter
