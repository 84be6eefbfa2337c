// SPDX-License-Identifier: BSD-3-Clause
// One-dimensional interpolants through knots (x[i], y[i]), x strictly increasing, each
// evaluated at sorted query abscissas inside [x[0], x[n-1]]. They reproduce what SciPy's
// interp1d('linear'), CubicSpline (not-a-knot), PchipInterpolator, Akima1DInterpolator and
// interp1d's other kinds compute, in O(n + m), with no dense matrix.
//
// The correction itself does not call Interpolate(): it re-estimates the artifacts in one
// stream over the poses (Reinterpolation.h), built on the same formulas
// (HermiteFormulas.h, Interp1dFormulas.h). Interpolate() is the reference implementation
// of the whole-array interpolants, kept for the tests and the fuzzers that the stream must
// equal; only the quadratic B-spline, whose exact result is the whole solve, is computed
// whole by the correction too (InterpolateQuadratic()).
#ifndef Interpolants_h
#define Interpolants_h

#include <cstddef>
#include <vector>

namespace jitter
{

enum class Interpolant
{
  Linear,
  CubicNotAKnot,
  Pchip,
  Akima,
  // interp1d's kinds: the nearest knot (a query on the midpoint takes the earlier one, or
  // the later one for NearestUp), the knot before, the knot after, the degree-0 B-spline
  // (the knot before), the degree-1 B-spline, and the interpolating degree-2 B-spline
  // (make_interp_spline(k=2): knots at the midpoints of the sites).
  Nearest,
  NearestUp,
  Previous,
  Next,
  Zero,
  SLinear,
  Quadratic
};

// Fewer knots than the interpolant needs fall back to the highest order the knots allow:
// two knots give a straight line for every kind but the constant ones, three a parabola
// for the cubic spline.
// Requires n >= 2 and every query within [x[0], x[n-1]].
void Interpolate(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m);

// Reusable working memory, so that interpolating many axes allocates once.
struct InterpolationWorkspace
{
  std::vector<double> Slopes;        // (y[i+1] - y[i]) / (x[i+1] - x[i])
  std::vector<double> Derivatives;   // at the knots
  std::vector<double> Super, Pivots; // the cubic spline's tridiagonal elimination
  std::vector<double> Extended;      // Akima's slopes with two extra on each side
};

void Interpolate(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m, InterpolationWorkspace& workspace);

// The quadratic B-spline of several value sets on the same n >= 2 sites at once (two
// sites: the straight line), as Interpolate(Quadratic) gives each: axis a of site i is y[i * stride
// + a], and axis a of query q goes to values[q * stride + a], for a < axes. The collocation system
// is factorized once for all of them. The correction calls it on three axes.
void InterpolateQuadratic(const double* x, std::size_t n, const double* y, std::size_t stride,
  std::size_t axes, const double* queries, double* values, std::size_t m,
  InterpolationWorkspace& workspace);

} // namespace jitter

#endif
