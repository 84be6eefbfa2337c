// SPDX-License-Identifier: BSD-3-Clause
// The streaming re-estimation of a recording against the whole-array interpolants: for
// every joint, the knots are gathered here, interpolated with Interpolate() and compared
// with what the single pass over the poses wrote. PCHIP, Akima and the straight line must
// agree to the bit; the spline, whose back-substitution is cut where the rest weighs less
// than 2^-60, to rounding (1e-15 relative; in practice at most one unit in the last place).
#include "Reinterpolation.h"
#include "Interpolants.h"
#include "JitterTypes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{

using jitter::Interpolant;

constexpr std::uint8_t None = 0;
constexpr std::uint8_t Twitch = 1;
constexpr std::uint8_t Jump = 2;
constexpr std::uint8_t Held = 3;

struct Case
{
  std::size_t Poses = 0;
  std::size_t Joints = 0;
  std::vector<double> Times;
  std::vector<double> Positions;
  std::vector<std::uint8_t> Labels;
  std::vector<std::uint8_t> Missing;
};

// Smooth motion with uneven steps (0.2x to 5x of 1/120 s); runs of samples to estimate,
// missing samples and held ones scattered over every joint but the first and last pose.
Case MakeCase(
  std::size_t poses, std::size_t joints, double queryRate, double missingRate, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Case c;
  c.Poses = poses;
  c.Joints = joints;
  double t = 0.0;
  for (std::size_t p = 0; p < poses; ++p)
  {
    c.Times.push_back(t);
    t += (0.2 + 4.8 * unit(random) * unit(random)) / 120.0;
  }
  c.Positions.resize(poses * joints * 3);
  c.Labels.assign(poses * joints, None);
  c.Missing.assign(poses * joints, 0);
  for (std::size_t j = 0; j < joints; ++j)
  {
    const double phase = unit(random) * 6.0;
    for (std::size_t p = 0; p < poses; ++p)
    {
      double* xyz = c.Positions.data() + (p * joints + j) * 3;
      const double s = c.Times[p] * (1.0 + 0.1 * static_cast<double>(j));
      xyz[0] = std::sin(s * 3.0 + phase) + 0.01 * unit(random);
      xyz[1] = 0.5 * std::cos(s * 1.7 + phase) * s;
      xyz[2] = 1.0 + 0.2 * s * s - 0.05 * std::floor(s); // a kink per second
    }
    for (std::size_t p = 1; p + 1 < poses; ++p)
    {
      const std::size_t i = p * joints + j;
      const double draw = unit(random);
      if (draw < queryRate)
      {
        // A run of 1 to 12 samples to estimate (a twitch or a jump).
        const std::size_t length = 1 + static_cast<std::size_t>(unit(random) * 12.0);
        const std::uint8_t label = unit(random) < 0.5 ? Twitch : Jump;
        for (std::size_t q = p; q < std::min(p + length, poses - 1); ++q)
        {
          c.Labels[q * joints + j] = label;
        }
        p += length;
      }
      else if (draw < queryRate + missingRate)
      {
        c.Missing[i] = 1;
        double* xyz = c.Positions.data() + i * 3;
        xyz[0] = xyz[1] = xyz[2] = std::numeric_limits<double>::quiet_NaN();
      }
      else if (draw < queryRate + missingRate + 0.01)
      {
        c.Labels[i] = Held; // a knot like any other
      }
    }
  }
  return c;
}

bool IsQuery(std::uint8_t label)
{
  return label == Twitch || label == Jump;
}

// What the whole-array interpolant gives for every sample to estimate, from the gathered
// knots; other samples as they are.
std::vector<double> Expected(const Case& c, Interpolant kind)
{
  std::vector<double> out = c.Positions;
  for (std::size_t j = 0; j < c.Joints; ++j)
  {
    std::vector<double> x, queries;
    std::vector<double> y[3];
    std::vector<std::size_t> queryPoses;
    for (std::size_t p = 0; p < c.Poses; ++p)
    {
      const std::size_t i = p * c.Joints + j;
      if (IsQuery(c.Labels[i]))
      {
        queries.push_back(c.Times[p]);
        queryPoses.push_back(p);
      }
      else if (!c.Missing[i])
      {
        x.push_back(c.Times[p]);
        for (int a = 0; a < 3; ++a)
        {
          y[a].push_back(c.Positions[i * 3 + a]);
        }
      }
    }
    if (queries.empty() || x.size() < 2)
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      std::vector<double> v(queries.size());
      jitter::Interpolate(
        kind, x.data(), y[a].data(), x.size(), queries.data(), v.data(), queries.size());
      for (std::size_t q = 0; q < queries.size(); ++q)
      {
        if (std::isfinite(v[q]))
        {
          out[(queryPoses[q] * c.Joints + j) * 3 + a] = v[q];
        }
      }
    }
  }
  return out;
}

std::vector<double> Streamed(const Case& c, Interpolant kind)
{
  std::vector<double> out = c.Positions;
  std::vector<std::size_t> all;
  for (std::size_t j = 0; j < c.Joints; ++j)
  {
    all.push_back(j);
  }
  jitter::Reinterpolate(kind, c.Times.data(), c.Poses, c.Joints, { out.data(), c.Joints },
    c.Labels.data(), c.Missing.data(), all);
  return out;
}

// The same double (NaN where NaN) when `tolerance` is 0, else within it relative to 1 + |e|.
bool Same(double e, double s, double tolerance)
{
  if (std::isnan(e) || std::isnan(s))
  {
    return std::isnan(e) && std::isnan(s);
  }
  return tolerance == 0.0 ? e == s : std::fabs(e - s) <= tolerance * (1.0 + std::fabs(e));
}

// Compares sample by sample; `tolerance` 0 asks for the same doubles (NaN where NaN).
void ExpectSame(const Case& c, Interpolant kind, double tolerance, const std::string& what)
{
  const std::vector<double> expected = Expected(c, kind);
  const std::vector<double> streamed = Streamed(c, kind);
  std::size_t estimated = 0;
  std::size_t failures = 0;
  for (std::size_t i = 0; i < expected.size() && failures < 5; ++i)
  {
    const std::size_t sample = i / 3;
    estimated += IsQuery(c.Labels[sample]) && i % 3 == 0;
    const double e = expected[i];
    const double s = streamed[i];
    const bool same = Same(e, s, tolerance);
    if (!same)
    {
      ++failures;
      ADD_FAILURE() << what << ": pose " << sample / c.Joints << ", joint " << sample % c.Joints
                    << ", axis " << i % 3 << ": whole-array " << e << ", streamed " << s
                    << " (difference " << s - e << ")";
    }
  }
  EXPECT_GT(estimated, 0u) << what << ": the case estimates nothing";
}

struct Kind
{
  Interpolant Value;
  double Tolerance;
  const char* Name;
};

const Kind Kinds[] = { { Interpolant::Linear, 0.0, "linear" }, { Interpolant::Pchip, 0.0, "pchip" },
  { Interpolant::Akima, 0.0, "akima" }, { Interpolant::CubicNotAKnot, 1e-15, "cubic" },
  { Interpolant::Nearest, 0.0, "nearest" }, { Interpolant::NearestUp, 0.0, "nearest-up" },
  { Interpolant::Previous, 0.0, "previous" }, { Interpolant::Next, 0.0, "next" },
  { Interpolant::Zero, 0.0, "zero" }, { Interpolant::SLinear, 0.0, "slinear" },
  { Interpolant::Quadratic, 1e-15, "quadratic" } };

TEST(Reinterpolation, LongDirtyRecordingsMatchTheWholeArrayInterpolants)
{
  for (const Kind& kind : Kinds)
  {
    for (unsigned seed = 1; seed <= 3; ++seed)
    {
      const Case c = MakeCase(4000, 7, 0.05, 0.02, seed);
      ExpectSame(
        c, kind.Value, kind.Tolerance, std::string(kind.Name) + " seed " + std::to_string(seed));
    }
  }
}

TEST(Reinterpolation, SparseArtifactsFarFromTheEndsMatch)
{
  // Few artifacts, so most are evaluated in the middle of the pass, the spline's from a
  // cut back-substitution.
  for (const Kind& kind : Kinds)
  {
    const Case c = MakeCase(20000, 3, 0.002, 0.001, 11);
    ExpectSame(c, kind.Value, kind.Tolerance, kind.Name);
  }
}

TEST(Reinterpolation, EveryKnotCountFromTwoUpMatches)
{
  // Two and three knots fall back to the line and (spline) the parabola; four and five
  // exercise both ends' formulas at once. Knots are every third pose, the rest estimated.
  for (const Kind& kind : Kinds)
  {
    for (std::size_t knots = 2; knots <= 9; ++knots)
    {
      Case c = MakeCase(3 * (knots - 1) + 1, 2, 0.0, 0.0, 5);
      for (std::size_t p = 0; p < c.Poses; ++p)
      {
        for (std::size_t j = 0; j < c.Joints; ++j)
        {
          c.Labels[p * c.Joints + j] = p % 3 == 0 ? None : (p % 2 ? Twitch : Jump);
        }
      }
      ExpectSame(c, kind.Value, kind.Tolerance,
        std::string(kind.Name) + ", " + std::to_string(knots) + " knots");
    }
  }
}

TEST(Reinterpolation, MissingSamplesAreNotKnotsAndSplitNothing)
{
  // Missing samples between a knot and the samples to estimate: the knots either side of
  // them are still the interval's.
  for (const Kind& kind : Kinds)
  {
    const Case c = MakeCase(3000, 4, 0.04, 0.3, 17);
    ExpectSame(c, kind.Value, kind.Tolerance, kind.Name);
  }
}

TEST(Reinterpolation, OnlyTheListedJointsChange)
{
  const Case c = MakeCase(500, 5, 0.05, 0.02, 23);
  for (const Kind& kind : Kinds)
  {
    std::vector<double> out = c.Positions;
    jitter::Reinterpolate(kind.Value, c.Times.data(), c.Poses, c.Joints, { out.data(), c.Joints },
      c.Labels.data(), c.Missing.data(), { 1, 3 });
    const std::vector<double> expected = Expected(c, kind.Value);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
    {
      const std::size_t joint = (i / 3) % c.Joints;
      if (joint == 1 || joint == 3)
      {
        changed += out[i] != c.Positions[i];
        EXPECT_TRUE(Same(expected[i], out[i], kind.Tolerance))
          << kind.Name << ": " << expected[i] << " " << out[i];
      }
      else if (!std::isnan(c.Positions[i]))
      {
        EXPECT_EQ(out[i], c.Positions[i]) << kind.Name << " changed joint " << joint;
      }
    }
    EXPECT_GT(changed, 0u) << kind.Name;
  }
}

TEST(Reinterpolation, AnOverflowingAxisKeepsTheStraightLine)
{
  // X alternates between the ends of the double range: the slopes of that axis overflow,
  // so Akima's and the spline's estimates are not finite and every sample keeps its value
  // (the line and PCHIP see the slope 0 between the equal knots either side), while Y and
  // Z are estimated as usual.
  Case c = MakeCase(400, 1, 0.0, 0.0, 29);
  for (std::size_t p = 0; p < c.Poses; ++p)
  {
    c.Positions[p * 3] = (p % 2 ? 1.7e308 : -1.7e308);
    c.Labels[p] = p % 10 == 5 ? Jump : None;
  }
  for (const Kind& kind : Kinds)
  {
    const std::vector<double> out = Streamed(c, kind.Value);
    for (std::size_t p = 0; p < c.Poses; ++p)
    {
      if (kind.Value == Interpolant::Akima || kind.Value == Interpolant::CubicNotAKnot)
      {
        EXPECT_EQ(out[p * 3], c.Positions[p * 3]) << kind.Name << ", pose " << p;
      }
    }
    ExpectSame(c, kind.Value, kind.Tolerance, kind.Name);
  }
}

} // namespace
