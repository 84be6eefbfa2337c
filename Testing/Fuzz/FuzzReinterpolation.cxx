// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target comparing the streaming re-estimation with the whole-array
// interpolants: the bytes choose the interpolant, timestamps from 2^-40 s to 2^23 s apart,
// values up to the double range, and which samples are knots, to estimate or missing.
// The line, PCHIP, Akima and the two-knot kinds must give the whole-array doubles exactly;
// the cubic spline and the quadratic B-spline, whose back-substitutions are cut, must leave
// everything but the samples to estimate alone and write only finite estimates. Samples to estimate
// with no knot on one side keep their value.
#include "Interpolants.h"
#include "Reinterpolation.h"

#include "FuzzBytes.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace
{

using jitter_fuzz::Bytes;

void Check(bool condition, const char* what, std::size_t sample)
{
  if (!condition)
  {
    std::fprintf(stderr, "broken at sample %zu: %s\n", sample, what);
    std::abort();
  }
}

bool SameDouble(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0 || (std::isnan(a) && std::isnan(b));
}

constexpr std::uint8_t Twitch = 1;
constexpr std::uint8_t Jump = 2;
constexpr std::uint8_t Held = 3;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Bytes bytes(data, size);
  const jitter::Interpolant kinds[] = { jitter::Interpolant::Linear,
    jitter::Interpolant::CubicNotAKnot, jitter::Interpolant::Pchip, jitter::Interpolant::Akima,
    jitter::Interpolant::Nearest, jitter::Interpolant::NearestUp, jitter::Interpolant::Previous,
    jitter::Interpolant::Next, jitter::Interpolant::Zero, jitter::Interpolant::SLinear,
    jitter::Interpolant::Quadratic };
  const jitter::Interpolant kind = kinds[bytes.Byte() % (sizeof(kinds) / sizeof(kinds[0]))];
  const std::size_t joints = 1 + bytes.Byte() % 3;

  std::vector<double> times;
  std::vector<double> positions;
  std::vector<std::uint8_t> labels;
  std::vector<std::uint8_t> missing;
  double t = 0.0;
  while (!bytes.Empty() && times.size() < 2000)
  {
    const std::uint8_t step = bytes.Byte();
    if (!times.empty())
    {
      const double next =
        t + ((step & 0x80) ? std::ldexp(1.0, (step & 0x3f) - 40) : 0.002 + step / 128.0);
      t = next > t ? next : std::nextafter(t, std::numeric_limits<double>::infinity());
    }
    times.push_back(t);
    for (std::size_t j = 0; j < joints; ++j)
    {
      const std::uint8_t role = bytes.Byte();
      const std::uint8_t kindOf = role % 8;
      labels.push_back(kindOf == 4 ? Twitch : kindOf == 5 ? Jump : kindOf == 7 ? Held : 0);
      missing.push_back(kindOf == 6);
      for (int a = 0; a < 3; ++a)
      {
        const std::uint8_t v = bytes.Byte();
        double value = (v - 127) / 8.0;
        if (v == 255)
        {
          const double raw = bytes.Double();
          value = std::isfinite(raw) ? raw : 1.7e308;
        }
        positions.push_back(kindOf == 6 && (role & 8) ? std::nan("") : value);
      }
    }
  }
  const std::size_t poses = times.size();
  if (poses == 0)
  {
    return 0;
  }

  std::vector<std::size_t> listed;
  for (std::size_t j = 0; j < joints; ++j)
  {
    listed.push_back(j);
  }
  std::vector<double> streamed = positions;
  jitter::Reinterpolate(kind, times.data(), poses, joints, { streamed.data(), joints },
    labels.data(), missing.data(), listed);

  const bool exact =
    kind != jitter::Interpolant::CubicNotAKnot && kind != jitter::Interpolant::Quadratic;
  for (std::size_t j = 0; j < joints; ++j)
  {
    std::vector<double> x;
    std::vector<double> y[3];
    std::vector<std::size_t> queries;
    for (std::size_t p = 0; p < poses; ++p)
    {
      const std::size_t i = p * joints + j;
      if (labels[i] == Twitch || labels[i] == Jump)
      {
        queries.push_back(p);
      }
      else
      {
        for (int a = 0; a < 3; ++a)
        {
          Check(SameDouble(streamed[3 * i + a], positions[3 * i + a]),
            "a knot or missing sample changed", i);
        }
        if (!missing[i])
        {
          x.push_back(times[p]);
          for (int a = 0; a < 3; ++a)
          {
            y[a].push_back(positions[3 * i + a]);
          }
        }
      }
    }
    // Samples with a knot on both sides are estimated; the others keep their value.
    std::vector<double> at;
    std::vector<std::size_t> bracketed;
    for (const std::size_t p : queries)
    {
      const std::size_t i = p * joints + j;
      if (x.size() >= 2 && times[p] > x.front() && times[p] < x.back())
      {
        at.push_back(times[p]);
        bracketed.push_back(p);
      }
      else
      {
        for (int a = 0; a < 3; ++a)
        {
          Check(SameDouble(streamed[3 * i + a], positions[3 * i + a]),
            "an unbracketed sample changed", i);
        }
      }
    }
    if (bracketed.empty())
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      std::vector<double> whole(at.size());
      jitter::Interpolate(
        kind, x.data(), y[a].data(), x.size(), at.data(), whole.data(), at.size());
      for (std::size_t q = 0; q < bracketed.size(); ++q)
      {
        const std::size_t i = bracketed[q] * joints + j;
        const double value = streamed[3 * i + a];
        if (exact)
        {
          const double expected = std::isfinite(whole[q]) ? whole[q] : positions[3 * i + a];
          Check(SameDouble(value, expected), "differs from the whole-array interpolant", i);
        }
        else
        {
          Check(std::isfinite(value) || SameDouble(value, positions[3 * i + a]),
            "a spline estimate is not finite", i);
        }
      }
    }
  }
  return 0;
}
