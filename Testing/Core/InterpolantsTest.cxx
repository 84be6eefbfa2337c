// SPDX-License-Identifier: BSD-3-Clause
// Properties of the interpolants, independent of any recording: what each reproduces
// exactly, monotonicity and overshoot, knots, uneven spacing and the small-count fallbacks.
#include "Interpolants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{

using jitter::Interpolant;

const Interpolant All[] = { Interpolant::Linear, Interpolant::CubicNotAKnot, Interpolant::Pchip,
  Interpolant::Akima };

// Uneven knots, from 0.1 to 9 with steps between 0.1 and 2.
const std::vector<double> Knots = { 0.1, 0.3, 0.4, 1.9, 2.0, 4.0, 4.5, 6.1, 7.0, 9.0 };

std::vector<double> Between(const std::vector<double>& x, int perInterval)
{
  std::vector<double> q;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
  {
    for (int k = 0; k < perInterval; ++k)
    {
      q.push_back(x[i] + (x[i + 1] - x[i]) * (k + 0.5) / perInterval);
    }
  }
  return q;
}

std::vector<double> Evaluate(Interpolant kind, const std::vector<double>& x,
  const std::vector<double>& y, const std::vector<double>& q)
{
  std::vector<double> v(q.size());
  jitter::Interpolate(kind, x.data(), y.data(), x.size(), q.data(), v.data(), q.size());
  return v;
}

TEST(Interpolants, EveryKindPassesExactlyThroughItsKnots)
{
  std::vector<double> y;
  for (const double x : Knots)
  {
    y.push_back(std::sin(x) * 3.0 + x * x * 0.1);
  }
  for (const Interpolant kind : All)
  {
    EXPECT_EQ(Evaluate(kind, Knots, y, Knots), y) << static_cast<int>(kind);
  }
}

TEST(Interpolants, CubicSplineReproducesAnyCubicOnUnevenKnots)
{
  auto cubic = [](double x) { return 0.7 * x * x * x - 2.0 * x * x + 0.5 * x - 3.0; };
  std::vector<double> y;
  for (const double x : Knots)
  {
    y.push_back(cubic(x));
  }
  const auto q = Between(Knots, 7);
  const auto v = Evaluate(Interpolant::CubicNotAKnot, Knots, y, q);
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    EXPECT_NEAR(v[i], cubic(q[i]), 1e-10 * (1.0 + std::fabs(cubic(q[i])))) << "x = " << q[i];
  }
}

TEST(Interpolants, CubicSplineOnFourKnotsIsTheCubicThroughThem)
{
  // Not-a-knot on four knots leaves a single cubic: it must be the interpolating one.
  const std::vector<double> x = { 0.0, 1.0, 2.5, 3.0 };
  auto cubic = [](double t) { return -t * t * t + 4.0 * t * t - t + 2.0; };
  std::vector<double> y;
  for (const double t : x)
  {
    y.push_back(cubic(t));
  }
  const auto q = Between(x, 5);
  const auto v = Evaluate(Interpolant::CubicNotAKnot, x, y, q);
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    EXPECT_NEAR(v[i], cubic(q[i]), 1e-12);
  }
}

TEST(Interpolants, CubicSplineOnThreeKnotsIsTheParabolaThroughThem)
{
  const std::vector<double> x = { -1.0, 0.5, 2.0 };
  auto parabola = [](double t) { return 3.0 * t * t - t + 0.25; };
  const std::vector<double> y = { parabola(-1.0), parabola(0.5), parabola(2.0) };
  const auto q = Between(x, 6);
  const auto v = Evaluate(Interpolant::CubicNotAKnot, x, y, q);
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    EXPECT_NEAR(v[i], parabola(q[i]), 1e-12);
  }
}

TEST(Interpolants, TwoKnotsGiveAStraightLineForEveryKind)
{
  const std::vector<double> x = { 1.0, 3.0 };
  const std::vector<double> y = { 2.0, -2.0 };
  const std::vector<double> q = { 1.5, 2.0, 2.5 };
  for (const Interpolant kind : All)
  {
    const auto v = Evaluate(kind, x, y, q);
    EXPECT_DOUBLE_EQ(v[0], 1.0);
    EXPECT_DOUBLE_EQ(v[1], 0.0);
    EXPECT_DOUBLE_EQ(v[2], -1.0);
  }
}

TEST(Interpolants, EveryKindReproducesStraightLines)
{
  std::vector<double> y;
  for (const double x : Knots)
  {
    y.push_back(-1.25 * x + 4.0);
  }
  const auto q = Between(Knots, 5);
  for (const Interpolant kind : All)
  {
    const auto v = Evaluate(kind, Knots, y, q);
    for (std::size_t i = 0; i < q.size(); ++i)
    {
      EXPECT_NEAR(v[i], -1.25 * q[i] + 4.0, 1e-12) << static_cast<int>(kind) << " x = " << q[i];
    }
  }
}

TEST(Interpolants, LinearIsPiecewiseLinearBetweenNeighbours)
{
  const std::vector<double> x = { 0.0, 1.0, 4.0 };
  const std::vector<double> y = { 0.0, 10.0, 4.0 };
  const auto v = Evaluate(Interpolant::Linear, x, y, { 0.5, 2.5 });
  EXPECT_DOUBLE_EQ(v[0], 5.0);
  EXPECT_DOUBLE_EQ(v[1], 7.0); // halfway between 10 and 4
}

TEST(Interpolants, PchipPreservesMonotonicityAndNeverOvershoots)
{
  // A monotone staircase with flat parts and a steep step: a cubic spline rings here.
  const std::vector<double> x = { 0.0, 0.5, 1.0, 1.2, 3.0, 3.1, 5.0, 6.5 };
  const std::vector<double> y = { 0.0, 0.0, 0.1, 5.0, 5.1, 9.0, 9.0, 9.5 };
  const auto q = Between(x, 40);
  const auto v = Evaluate(Interpolant::Pchip, x, y, q);
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    if (i > 0)
    {
      EXPECT_GE(v[i], v[i - 1]) << "x = " << q[i];
    }
    // Within each interval the curve stays between the two knot values.
    std::size_t k = 0;
    while (k + 2 < x.size() && q[i] >= x[k + 1])
    {
      ++k;
    }
    EXPECT_GE(v[i], std::min(y[k], y[k + 1]) - 1e-15) << "x = " << q[i];
    EXPECT_LE(v[i], std::max(y[k], y[k + 1]) + 1e-15) << "x = " << q[i];
  }
  // Flat data stays flat where it is flat.
  EXPECT_EQ(Evaluate(Interpolant::Pchip, x, y, { 0.25 })[0], 0.0);
  EXPECT_GE(Evaluate(Interpolant::Pchip, x, y, { 5.5 })[0], 9.0);
  // The cubic spline, by contrast, overshoots on the same data (so the check can fail).
  const auto spline = Evaluate(Interpolant::CubicNotAKnot, x, y, q);
  bool overshoots = false;
  for (std::size_t i = 1; i < q.size(); ++i)
  {
    overshoots = overshoots || spline[i] < spline[i - 1];
  }
  EXPECT_TRUE(overshoots);
}

TEST(Interpolants, PchipAndAkimaKeepALocalExtremumLocal)
{
  // A single bump: outside the bump's two intervals both stay exactly flat.
  const std::vector<double> x = { 0, 1, 2, 3, 4, 5, 6, 7, 8 };
  const std::vector<double> y = { 1, 1, 1, 1, 3, 1, 1, 1, 1 };
  for (const Interpolant kind : { Interpolant::Pchip, Interpolant::Akima })
  {
    const auto v = Evaluate(kind, x, y, { 0.5, 1.5, 6.5, 7.5 });
    for (const double value : v)
    {
      EXPECT_DOUBLE_EQ(value, 1.0) << static_cast<int>(kind);
    }
  }
}

TEST(Interpolants, AkimaMatchesHandComputedSlopes)
{
  // Knots 0..4, y = 0, 1, 1, 2, 4: secant slopes m = 1, 0, 1, 2, extended to the left by
  // 2*1-0 = 2 and 2*2-1 = 3, to the right by 2*2-1 = 3 and 2*3-2 = 4.
  // Slope at x = 1: weights |1-0| = 1 (right pair) and |1-2| = 1 (left pair): (1 + 0) / 2.
  // Slope at x = 2: weights |2-1| = 1 and |0-1| = 1: (0 + 1) / 2.
  // On [1, 2] (h = 1, secant 0, end slopes 0.5, 0.5) the Hermite cubic is
  // 1 + 0.5 s - 1.5 s^2 + s^3, which is 1 at s = 0.5 and 1.056 at s = 0.2.
  const std::vector<double> x = { 0, 1, 2, 3, 4 };
  const std::vector<double> y = { 0, 1, 1, 2, 4 };
  const auto v = Evaluate(Interpolant::Akima, x, y, { 1.2, 1.5 });
  EXPECT_NEAR(v[0], 1.0 + 0.5 * 0.2 - 1.5 * 0.04 + 0.008, 1e-15);
  EXPECT_NEAR(v[1], 1.0, 1e-15);
}

} // namespace
