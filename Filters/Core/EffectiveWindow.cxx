// SPDX-License-Identifier: BSD-3-Clause
#include "EffectiveWindow.h"

#include <cmath>

namespace jitter
{

double WindowInSeconds(double window, WindowUnit unit)
{
  // Division, not multiplication by 0.001: 200 / 1000 rounds to the same double as the
  // literal 0.2, which is what a user typing "0.2 s" gets.
  return unit == WindowUnit::Milliseconds ? window / 1000.0 : window;
}

std::vector<std::size_t> EffectiveWindows(
  const double* times, std::size_t poses, double window, WindowUnit unit)
{
  std::vector<std::size_t> windows(poses, 0);
  if (unit == WindowUnit::Poses)
  {
    const auto w = static_cast<std::size_t>(window);
    for (auto& value : windows)
    {
      value = w;
    }
    return windows;
  }

  const double seconds = WindowInSeconds(window, unit);
  // The first pose i with t[i] - t[p] >= W never moves backwards as p grows (floating-point
  // subtraction is monotone), so one forward scan serves every pose: O(T) instead of O(T*w).
  std::size_t stop = 0;
  for (std::size_t p = 0; p < poses; ++p)
  {
    if (stop < p)
    {
      stop = p;
    }
    while (stop < poses && !(times[stop] - times[p] >= seconds))
    {
      ++stop;
    }
    if (stop == poses)
    {
      // The recording ends before the window does: the window is the rest of it.
      windows[p] = poses - 1 - p;
      continue;
    }
    std::size_t w = stop - p;
    const double reached = times[stop] - times[p];
    const double before = stop == p ? 0.0 : times[stop - 1] - times[p];
    if (w > 0 && stop != poses - 1 && std::fabs(seconds - before) < std::fabs(seconds - reached))
    {
      --w;
    }
    windows[p] = w;
  }
  return windows;
}

} // namespace jitter
