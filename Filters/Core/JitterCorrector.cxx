// SPDX-License-Identifier: BSD-3-Clause
#include "JitterCorrector.h"

#include "EffectiveWindow.h"
#include "Interpolants.h"
#include "JitterError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace jitter
{
namespace
{

// Euclidean distance in data units, with the operation order the specification fixes so
// that thresholds are met or missed exactly as in the reference.
inline double Distance(const double* a, const double* b)
{
  const double dx = b[0] - a[0];
  const double dy = b[1] - a[1];
  const double dz = b[2] - a[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

inline bool IsCorrected(std::uint8_t label)
{
  return label == static_cast<std::uint8_t>(Label::Twitch) ||
         label == static_cast<std::uint8_t>(Label::Jump);
}

class Corrector
{
public:
  Corrector(const RecordingView& in, const Parameters& parameters, Result& out)
    : In(in)
    , Params(parameters)
    , Out(out)
    , Stride(in.Joints * 3)
  {
  }

  void Run()
  {
    const std::size_t poses = In.Poses;
    const std::size_t joints = In.Joints;
    Out.Positions.assign(In.Positions, In.Positions + poses * Stride);
    Out.Labels.assign(poses * joints, static_cast<std::uint8_t>(Label::None));
    Out.Speeds.assign(poses * joints, 0.0);
    Out.Totals = Counts{};
    FindMissing();
    if (poses < 2 || joints == 0)
    {
      ComputeSpeeds();
      return;
    }

    const std::vector<std::size_t> windows =
      EffectiveWindows(In.Times, poses, Params.Window, Params.Unit);
    const double scale = Params.MetresPerUnit;
    const double threshold = Params.VelocityThreshold;

    // Joints are independent, so visiting every joint at pose p before pose p + 1 gives
    // the same result as one joint at a time, while reading the data in memory order.
    for (std::size_t p = 1; p < poses; ++p)
    {
      const double dt = In.Times[p] - In.Times[p - 1];
      const std::size_t w = windows[p];
      for (std::size_t j = 0; j < joints; ++j)
      {
        if (IsCorrected(Out.Labels[p * joints + j]))
        {
          continue; // corrected once: never detected or corrected again
        }
        if (Out.Missing[p * joints + j] || Out.Missing[(p - 1) * joints + j])
        {
          continue; // nothing is detected against, or across, a missing sample
        }
        const double* reference = CorrectedAt(p - 1, j);
        const double speed = scale * Distance(reference, InputAt(p, j)) / dt;
        if (!(speed > threshold) || p == poses - 1)
        {
          continue; // the output already holds the input position
        }
        if (w < 2)
        {
          // Too short a window to interpolate: hold the ORIGINAL previous position.
          std::copy_n(InputAt(p - 1, j), 3, CorrectedAt(p, j));
          SetLabel(p, j, Label::Held);
          continue;
        }
        const std::size_t last = std::min(p + w, poses) - 1;
        for (std::size_t k = p + 1; k <= last; ++k)
        {
          if (Out.Missing[k * joints + j])
          {
            // A gap cuts the window: the artifact cannot be bounded, so it is left.
            SetLabel(p, j, Label::Detected);
            break;
          }
          // Divided by the single step dt, not by t[k] - t[p-1], as the reference does.
          const double back = scale * Distance(reference, InputAt(k, j)) / dt;
          if (back < threshold)
          {
            Resolve(p, j, k, Label::Twitch, Params.CorrectTwitches, Out.Totals.Twitches);
            break;
          }
          if (k == p + w - 1 || k == poses - 1)
          {
            Resolve(p, j, k, Label::Jump, Params.CorrectJumps, Out.Totals.Jumps);
            break;
          }
        }
      }
    }
    if (Params.InterpolationMethod != Method::Default)
    {
      Reinterpolate();
    }
    ComputeSpeeds();
  }

private:
  const double* InputAt(std::size_t p, std::size_t j) const
  {
    return In.Positions + p * Stride + j * 3;
  }
  double* CorrectedAt(std::size_t p, std::size_t j)
  {
    return Out.Positions.data() + p * Stride + j * 3;
  }
  void SetLabel(std::size_t p, std::size_t j, Label label)
  {
    Out.Labels[p * In.Joints + j] = static_cast<std::uint8_t>(label);
  }

  // An artifact starting at pose p ends at pose b: interpolate it, or leave the event as
  // it is (labelled) when that kind of correction is off.
  void Resolve(std::size_t p,
    std::size_t j,
    std::size_t b,
    Label kind,
    bool enabled,
    std::size_t& counter)
  {
    if (!enabled)
    {
      SetLabel(p, j, Label::Detected);
      return;
    }
    Interpolate(p - 1, b, j, kind);
    ++counter;
  }

  // Anchors: the corrected pose a and the ORIGINAL pose b; b itself is not modified.
  void Interpolate(std::size_t a, std::size_t b, std::size_t j, Label kind)
  {
    const double* start = CorrectedAt(a, j);
    const double* end = InputAt(b, j);
    const double span = In.Times[b] - In.Times[a];
    for (std::size_t q = a + 1; q < b; ++q)
    {
      const double f = (In.Times[q] - In.Times[a]) / span;
      double* target = CorrectedAt(q, j);
      for (int axis = 0; axis < 3; ++axis)
      {
        target[axis] = start[axis] - f * (start[axis] - end[axis]);
      }
      SetLabel(q, j, kind);
    }
    Out.Totals.CorrectedPoints += b - a - 1;
  }

  void FindMissing()
  {
    const std::size_t samples = In.Poses * In.Joints;
    Out.Missing.assign(samples, 0);
    for (std::size_t i = 0; i < samples; ++i)
    {
      const double* xyz = In.Positions + 3 * i;
      const bool finite = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
      const bool zero = xyz[0] == 0.0 && xyz[1] == 0.0 && xyz[2] == 0.0;
      Out.Missing[i] = !finite || (Params.TreatZerosAsMissing && zero);
    }
  }

  // NaN where the sample is missing; 0 at the first pose and where the previous sample is
  // missing (a track starts there), so no NaN reaches a valid sample.
  void ComputeSpeeds()
  {
    const std::size_t joints = In.Joints;
    for (std::size_t j = 0; j < joints && In.Poses > 0; ++j)
    {
      if (Out.Missing[j])
      {
        Out.Speeds[j] = std::numeric_limits<double>::quiet_NaN();
      }
    }
    for (std::size_t p = 1; p < In.Poses; ++p)
    {
      const double dt = In.Times[p] - In.Times[p - 1];
      for (std::size_t j = 0; j < joints; ++j)
      {
        const std::size_t i = p * joints + j;
        if (Out.Missing[i])
        {
          Out.Speeds[i] = std::numeric_limits<double>::quiet_NaN();
        }
        else if (!Out.Missing[i - joints])
        {
          Out.Speeds[i] =
            Params.MetresPerUnit * Distance(CorrectedAt(p - 1, j), CorrectedAt(p, j)) / dt;
        }
      }
    }
  }

  // Every twitch or jump sample of a joint is estimated again, per axis, from all the
  // joint's remaining samples (untouched, held, detected; never missing ones).
  void Reinterpolate()
  {
    const std::size_t joints = In.Joints;
    Interpolant kind = Interpolant::Linear;
    switch (Params.InterpolationMethod)
    {
      case Method::Cubic:
        kind = Interpolant::CubicNotAKnot;
        break;
      case Method::Pchip:
        kind = Interpolant::Pchip;
        break;
      case Method::Akima:
        kind = Interpolant::Akima;
        break;
      default:
        break;
    }
    std::vector<std::size_t> knotPoses;
    std::vector<std::size_t> queryPoses;
    std::vector<double> knotTimes, knotValues, queryTimes, queryValues;
    InterpolationWorkspace workspace;
    for (std::size_t j = 0; j < joints; ++j)
    {
      knotPoses.clear();
      queryPoses.clear();
      for (std::size_t p = 0; p < In.Poses; ++p)
      {
        const std::size_t i = p * joints + j;
        if (IsCorrected(Out.Labels[i]))
        {
          queryPoses.push_back(p);
        }
        else if (!Out.Missing[i])
        {
          knotPoses.push_back(p);
        }
      }
      // Detection only corrects between two valid samples it leaves alone, so the knots
      // always bracket the queries; the check keeps a broken invariant from extrapolating.
      if (queryPoses.empty() || knotPoses.size() < 2 || queryPoses.front() < knotPoses.front() ||
          queryPoses.back() > knotPoses.back())
      {
        continue;
      }
      knotTimes.resize(knotPoses.size());
      knotValues.resize(knotPoses.size());
      queryTimes.resize(queryPoses.size());
      queryValues.resize(queryPoses.size());
      for (std::size_t k = 0; k < knotPoses.size(); ++k)
      {
        knotTimes[k] = In.Times[knotPoses[k]];
      }
      for (std::size_t q = 0; q < queryPoses.size(); ++q)
      {
        queryTimes[q] = In.Times[queryPoses[q]];
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        for (std::size_t k = 0; k < knotPoses.size(); ++k)
        {
          knotValues[k] = CorrectedAt(knotPoses[k], j)[axis];
        }
        jitter::Interpolate(kind,
          knotTimes.data(),
          knotValues.data(),
          knotTimes.size(),
          queryTimes.data(),
          queryValues.data(),
          queryTimes.size(),
          workspace);
        for (std::size_t q = 0; q < queryPoses.size(); ++q)
        {
          // Knots closer in time than double precision can resolve can make a spline
          // overflow; such a sample keeps its straight-line estimate, which cannot.
          if (std::isfinite(queryValues[q]))
          {
            CorrectedAt(queryPoses[q], j)[axis] = queryValues[q];
          }
        }
      }
    }
  }

  const RecordingView& In;
  const Parameters& Params;
  Result& Out;
  const std::size_t Stride;
};

} // namespace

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
  else if (parameters.Unit != WindowUnit::Poses && parameters.Unit != WindowUnit::Seconds &&
           parameters.Unit != WindowUnit::Milliseconds)
  {
    why << "WindowUnit must be Poses (0), Seconds (1) or Milliseconds (2), got "
        << static_cast<int>(parameters.Unit);
  }
  else if (static_cast<int>(parameters.InterpolationMethod) < 0 ||
           static_cast<int>(parameters.InterpolationMethod) > 4)
  {
    why << "InterpolationMethod must be Default (0), Linear (1), Cubic (2), PCHIP (3) or "
           "Akima (4), got "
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

Result Correct(const RecordingView& recording, const Parameters& parameters)
{
  std::string why = ValidateParameters(parameters);
  if (why.empty())
  {
    why = ValidateTimes(recording.Times, recording.Poses);
  }
  if (!why.empty())
  {
    throw Error(why);
  }
  Result result;
  Corrector(recording, parameters, result).Run();
  return result;
}

} // namespace jitter
