// SPDX-License-Identifier: BSD-3-Clause
// interp1d's kinds as whole-array interpolants, against values worked out by hand: the
// nearest knot and its ties, the knot before and after, the degree-1 B-spline, and the
// degree-2 B-spline, which reproduces any parabola exactly.
#include "Interpolants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{

using jitter::Interpolant;

std::vector<double> At(Interpolant kind, const std::vector<double>& x, const std::vector<double>& y,
  const std::vector<double>& queries)
{
  std::vector<double> values(queries.size());
  jitter::Interpolate(
    kind, x.data(), y.data(), x.size(), queries.data(), values.data(), queries.size());
  return values;
}

const std::vector<double> X = { 0.0, 1.0, 3.0 };
const std::vector<double> Y = { 10.0, 20.0, 40.0 };
// Midpoints 0.5 and 2.0 are queries too: the ties.
const std::vector<double> Queries = { 0.25, 0.5, 0.75, 1.5, 2.0, 2.5 };

TEST(Interp1dKinds, NearestTakesTheEarlierKnotOnATie)
{
  EXPECT_EQ(At(Interpolant::Nearest, X, Y, Queries),
    (std::vector<double>{ 10.0, 10.0, 20.0, 20.0, 20.0, 40.0 }));
}

TEST(Interp1dKinds, NearestUpTakesTheLaterKnotOnATie)
{
  EXPECT_EQ(At(Interpolant::NearestUp, X, Y, Queries),
    (std::vector<double>{ 10.0, 20.0, 20.0, 20.0, 40.0, 40.0 }));
}

TEST(Interp1dKinds, PreviousZeroAndNext)
{
  const std::vector<double> before = { 10.0, 10.0, 10.0, 20.0, 20.0, 20.0 };
  EXPECT_EQ(At(Interpolant::Previous, X, Y, Queries), before);
  EXPECT_EQ(At(Interpolant::Zero, X, Y, Queries), before);
  EXPECT_EQ(At(Interpolant::Next, X, Y, Queries),
    (std::vector<double>{ 20.0, 20.0, 20.0, 40.0, 40.0, 40.0 }));
}

TEST(Interp1dKinds, TwoKnotsAreEnough)
{
  const std::vector<double> x = { 2.0, 4.0 };
  const std::vector<double> y = { -1.0, 1.0 };
  EXPECT_EQ(At(Interpolant::Nearest, x, y, { 3.0, 3.5 }), (std::vector<double>{ -1.0, 1.0 }));
  EXPECT_EQ(At(Interpolant::NearestUp, x, y, { 2.5, 3.0 }), (std::vector<double>{ -1.0, 1.0 }));
  EXPECT_EQ(At(Interpolant::Next, x, y, { 2.1 }), (std::vector<double>{ 1.0 }));
  EXPECT_NEAR(At(Interpolant::SLinear, x, y, { 2.5 })[0], -0.5, 1e-15);
}

TEST(Interp1dKinds, SLinearIsTheStraightLine)
{
  const std::vector<double> values = At(Interpolant::SLinear, X, Y, Queries);
  const std::vector<double> expected = { 12.5, 15.0, 17.5, 25.0, 30.0, 35.0 };
  for (std::size_t q = 0; q < Queries.size(); ++q)
  {
    EXPECT_NEAR(values[q], expected[q], 1e-13) << Queries[q];
  }
}

double Parabola(double t)
{
  return 3.0 * t * t - 2.0 * t + 1.0;
}

TEST(Interp1dKinds, QuadraticReproducesParabolasOnUnevenSites)
{
  for (const std::vector<double>& x : { std::vector<double>{ 0.0, 0.3, 1.1, 1.5, 2.6, 3.0 },
         std::vector<double>{ -1.0, 0.0, 4.0 }, // three sites: one quadratic piece
         std::vector<double>{ 0.0, 0.01, 0.02, 5.0, 5.01, 9.0, 9.5 } })
  {
    std::vector<double> y;
    for (const double t : x)
    {
      y.push_back(Parabola(t));
    }
    std::vector<double> queries;
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
    {
      for (const double f : { 0.1, 0.5, 0.77 })
      {
        queries.push_back(x[i] + f * (x[i + 1] - x[i]));
      }
    }
    const std::vector<double> values = At(Interpolant::Quadratic, x, y, queries);
    for (std::size_t q = 0; q < queries.size(); ++q)
    {
      EXPECT_NEAR(values[q], Parabola(queries[q]), 1e-10 * (1.0 + std::fabs(Parabola(queries[q]))))
        << "at " << queries[q] << " of " << x.size() << " sites";
    }
  }
}

TEST(Interp1dKinds, QuadraticIsNotTheLineWhereTheDataCurve)
{
  // On y = t^2 at 0, 1, 2, 3 the spline is the parabola: 2.25 at 1.5, where the line gives
  // 2.5.
  const std::vector<double> x = { 0.0, 1.0, 2.0, 3.0 };
  const std::vector<double> y = { 0.0, 1.0, 4.0, 9.0 };
  EXPECT_NEAR(At(Interpolant::Quadratic, x, y, { 1.5 })[0], 2.25, 1e-13);
}

TEST(Interp1dKinds, QuadraticWithTwoSitesFallsBackToTheLine)
{
  // SciPy refuses fewer than three sites; the correction keeps the straight line.
  EXPECT_NEAR(At(Interpolant::Quadratic, { 0.0, 2.0 }, { 1.0, 5.0 }, { 0.5 })[0], 2.0, 1e-15);
}

} // namespace
