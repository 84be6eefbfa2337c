// SPDX-License-Identifier: BSD-3-Clause
#include "ParameterChecks.h"

#include "Methods.h"

#include <cmath>
#include <sstream>

namespace jitter
{

std::string ValidateParameters(const Parameters& parameters)
{
  std::ostringstream why;
  if (!std::isfinite(parameters.VelocityThreshold) || parameters.VelocityThreshold <= 0.0)
  {
    why << "VelocityThreshold must be a finite number of m/s greater than 0, got "
        << parameters.VelocityThreshold;
  }
  else if (!std::isfinite(parameters.Window) || parameters.Window < 0.0)
  {
    why << "Window must be a finite number greater than or equal to 0, got " << parameters.Window;
  }
  else if (parameters.Unit == WindowUnit::Poses &&
           (parameters.Window != std::floor(parameters.Window) || parameters.Window > 1e9))
  {
    why << "Window in poses must be a whole number of poses, got " << parameters.Window;
  }
  else if (!FindWindowUnit(parameters.Unit))
  {
    why << "WindowUnit must be " << WindowUnitChoices() << ", got "
        << static_cast<int>(parameters.Unit);
  }
  else if (!FindMethod(parameters.InterpolationMethod))
  {
    why << "InterpolationMethod must be " << MethodChoices() << ", got "
        << static_cast<int>(parameters.InterpolationMethod);
  }
  else if (!std::isfinite(parameters.MetresPerUnit) || parameters.MetresPerUnit <= 0.0)
  {
    why << "the length unit must be a positive number of metres per unit, got "
        << parameters.MetresPerUnit;
  }
  return why.str();
}

std::string ValidateTimes(const double* times, std::size_t poses)
{
  std::ostringstream why;
  for (std::size_t p = 0; p < poses; ++p)
  {
    if (!std::isfinite(times[p]))
    {
      why.precision(17);
      why << "the timestamp of pose " << p << " is not a finite number (" << times[p] << ")";
      break;
    }
    if (p > 0 && !(times[p] > times[p - 1]))
    {
      why.precision(17);
      why << "timestamps must increase strictly, but pose " << p << " is at " << times[p]
          << " s and pose " << p - 1 << " at " << times[p - 1] << " s";
      break;
    }
  }
  if (why.str().empty() && poses > 1 && !std::isfinite(times[poses - 1] - times[0]))
  {
    why.precision(17);
    why << "the recording spans from " << times[0] << " s to " << times[poses - 1]
        << " s, too long a time to compute with";
  }
  return why.str();
}

} // namespace jitter
