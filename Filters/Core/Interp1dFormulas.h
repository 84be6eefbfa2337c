// SPDX-License-Identifier: BSD-3-Clause
// The arithmetic of SciPy's interp1d kinds other than linear and cubic, one interval (or
// one knot span) at a time. The whole-array interpolants (Interpolants.cxx) and the
// streaming re-estimation (Reinterpolation.cxx) both build on these, so that the two give
// the same doubles; every operation and its order is SciPy's (interp1d, BSpline,
// make_interp_spline at SciPy 1.10).
#ifndef Interp1dFormulas_h
#define Interp1dFormulas_h

#include "Interpolants.h"

#include <cstddef>

namespace jitter
{
namespace formulas
{

// Whether a kind's value between two knots depends only on those two knots.
constexpr bool IsTwoKnotKind(Interpolant kind)
{
  return kind == Interpolant::Nearest || kind == Interpolant::NearestUp ||
         kind == Interpolant::Previous || kind == Interpolant::Next || kind == Interpolant::Zero ||
         kind == Interpolant::SLinear;
}

// The value at x (x0 < x < x1) of the two-knot kinds, from the knots (x0, y0), (x1, y1).
inline double TwoKnotValue(Interpolant kind, double x0, double x1, double y0, double y1, double x)
{
  switch (kind)
  {
    case Interpolant::Nearest:
    case Interpolant::NearestUp:
    {
      // interp1d's boundaries: each site halved first, then added.
      const double middle = x0 / 2.0 + x1 / 2.0;
      const bool earlier = kind == Interpolant::Nearest ? x <= middle : x < middle;
      return earlier ? y0 : y1;
    }
    case Interpolant::Previous:
    case Interpolant::Zero: // the degree-0 B-spline: the value of the span's left site
      return y0;
    case Interpolant::Next:
      return y1;
    default:
    {
      // The degree-1 B-spline, as de Boor's recursion weighs the two coefficients (which
      // equal the values: the collocation matrix of degree 1 is the identity).
      const double w = 1.0 / (x1 - x0);
      return y0 * (w * (x1 - x)) + y1 * (w * (x - x0));
    }
  }
}

// The knots of make_interp_spline(k=2) through the sites x[0..n-1] (n >= 3), by index:
// x[0] three times, the midpoints (x[i] + x[i+1]) / 2 of consecutive sites (added first,
// then halved) but the first and the last, x[n-1] three times; n + 3 knots.
template<typename Sites>
double QuadraticKnot(const Sites& x, std::size_t n, std::size_t j)
{
  if (j <= 2)
  {
    return x(0);
  }
  if (j >= n)
  {
    return x(n - 1);
  }
  return (x(j - 2) + x(j - 1)) / 2.0;
}

// The three degree-2 B-splines that do not vanish on the knot span [t[1], t[2]] of the
// knots t[0..3] (knots j-1 .. j+2 of span j), at v: the values of B[j-2], B[j-1], B[j], by
// de Boor's recursion as SciPy's BSpline evaluates them (a B-spline over equal knots is 0).
inline void QuadraticBasisOf(const double t[4], double v, double b[3])
{
  // Degree 1, on [t1, t2].
  double h0 = 0.0;
  double h1 = 0.0;
  if (t[2] != t[1])
  {
    const double w = 1.0 / (t[2] - t[1]);
    h0 = 0.0 + w * (t[2] - v);
    h1 = w * (v - t[1]);
  }
  // Degree 2, on [t0, t2] and [t1, t3].
  double h2 = 0.0;
  const double hh0 = h0;
  const double hh1 = h1;
  h0 = 0.0;
  if (t[2] != t[0])
  {
    const double w = hh0 / (t[2] - t[0]);
    h0 += w * (t[2] - v);
    h1 = w * (v - t[0]);
  }
  else
  {
    h1 = 0.0;
  }
  if (t[3] != t[1])
  {
    const double w = hh1 / (t[3] - t[1]);
    h1 += w * (t[3] - v);
    h2 = w * (v - t[1]);
  }
  b[0] = h0;
  b[1] = h1;
  b[2] = h2;
}

// The same on knot span j (knot[j] <= v <= knot[j+1], 2 <= j <= n - 1).
template<typename Knot>
void QuadraticBasis(const Knot& knot, std::size_t j, double v, double b[3])
{
  const double t[4] = { knot(j - 1), knot(j), knot(j + 1), knot(j + 2) };
  QuadraticBasisOf(t, v, b);
}

// Row i of the collocation system of n sites: the B-splines i-1, i, i+1 at site i (the
// first and the last rows have one B-spline only, equal to 1 there).
struct QuadraticRow
{
  double Sub, Diagonal, Super;
};

// The knot span of site i of n: where its collocation row's three B-splines are taken.
inline std::size_t QuadraticSiteSpan(std::size_t i, std::size_t n)
{
  return i + 1 < 2 ? 2 : (i + 1 > n - 1 ? n - 1 : i + 1);
}

// The knot span holding v, between sites k and k + 1 (x[k] < v < x[k+1]) of n sites.
template<typename Knot>
std::size_t QuadraticQuerySpan(const Knot& knot, std::size_t k, std::size_t n, double v)
{
  std::size_t j = v < knot(k + 2) ? k + 1 : k + 2;
  return j < 2 ? 2 : (j > n - 1 ? n - 1 : j);
}

// Row i of the collocation system from the B-splines j-2 .. j of the site's span j at the
// site, each in the column of its index, as SciPy's _colloc fills it.
inline QuadraticRow QuadraticRowOf(std::size_t i, std::size_t j, const double b[3])
{
  QuadraticRow row{ 0.0, 0.0, 0.0 };
  for (std::size_t a = 0; a < 3; ++a)
  {
    const std::size_t column = j - 2 + a;
    if (column + 1 == i)
    {
      row.Sub = b[a];
    }
    else if (column == i)
    {
      row.Diagonal = b[a];
    }
    else if (column == i + 1)
    {
      row.Super = b[a];
    }
  }
  return row;
}

// Row i of the collocation system of n >= 3 sites.
template<typename Site, typename Knot>
QuadraticRow QuadraticCollocationRow(const Site& x, const Knot& knot, std::size_t i, std::size_t n)
{
  const std::size_t j = QuadraticSiteSpan(i, n);
  double b[3];
  QuadraticBasis(knot, j, x(i), b);
  return QuadraticRowOf(i, j, b);
}

// The spline's value from the coefficients of the span's three B-splines and their values.
inline double QuadraticValue(double c0, double c1, double c2, const double b[3])
{
  double value = 0.0;
  value = value + c0 * b[0];
  value = value + c1 * b[1];
  return value + c2 * b[2];
}

} // namespace formulas
} // namespace jitter

#endif
