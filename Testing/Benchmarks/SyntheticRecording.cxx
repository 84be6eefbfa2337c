// SPDX-License-Identifier: BSD-3-Clause
#include "SyntheticRecording.h"

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>

namespace jitter_benchmarks
{

jitter::JointTable MakeRecording(std::size_t poses, std::size_t joints, double rate, bool dirty)
{
  jitter::JointTable table;
  std::mt19937_64 random(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> phase(joints), frequency(joints);
  for (std::size_t j = 0; j < joints; ++j)
  {
    table.JointNames.push_back("Joint" + std::to_string(j));
    phase[j] = 6.283185307179586 * unit(random);
    frequency[j] = 0.2 + 0.6 * unit(random);
  }
  table.Times.resize(poses);
  table.Positions.resize(poses * joints * 3);
  // Artifacts: from a pose on, a joint is thrown 0.3 m away for 1 or 2 poses (a twitch)
  // or moved for good (a jump), about once every 20 poses.
  std::vector<double> offset(joints * 3, 0.0);
  std::vector<std::size_t> twitchUntil(joints, 0);
  for (std::size_t p = 0; p < poses; ++p)
  {
    const double t = static_cast<double>(p) / rate;
    table.Times[p] = t;
    for (std::size_t j = 0; j < joints; ++j)
    {
      double* xyz = table.Positions.data() + (p * joints + j) * 3;
      const double a = 6.283185307179586 * frequency[j] * t + phase[j];
      xyz[0] = 0.1 * std::sin(a) + 0.01 * static_cast<double>(j);
      xyz[1] = 1.0 + 0.05 * std::cos(a);
      xyz[2] = 2.0 + 0.02 * std::sin(2.0 * a);
      double shift[3] = { 0.0, 0.0, 0.0 };
      if (dirty && p > 0 && unit(random) < 1.0 / 20.0)
      {
        const double kick = 0.3 * (unit(random) < 0.5 ? -1.0 : 1.0);
        if (unit(random) < 0.6)
        {
          twitchUntil[j] = p + 1 + (unit(random) < 0.5 ? 1 : 0);
          shift[1] = kick;
        }
        else
        {
          offset[j * 3] += kick;
        }
      }
      if (p < twitchUntil[j])
      {
        shift[1] = 0.3;
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        xyz[axis] += offset[j * 3 + static_cast<std::size_t>(axis)] + shift[axis];
      }
    }
  }
  return table;
}

const jitter::JointTable& CachedRecording(
  std::size_t poses, std::size_t joints, double rate, bool dirty)
{
  static std::map<std::tuple<std::size_t, std::size_t, double, bool>, jitter::JointTable> cache;
  const auto key = std::make_tuple(poses, joints, rate, dirty);
  auto found = cache.find(key);
  if (found == cache.end())
  {
    // One big recording at a time: a benchmark of another size drops the previous ones.
    cache.clear();
    found = cache.emplace(key, MakeRecording(poses, joints, rate, dirty)).first;
  }
  return found->second;
}

} // namespace jitter_benchmarks
