// SPDX-License-Identifier: BSD-3-Clause
// One-dimensional interpolants through knots (x[i], y[i]), x strictly increasing, each
// evaluated at sorted query abscissas inside [x[0], x[n-1]]. They reproduce what SciPy's
// interp1d('linear'), CubicSpline (not-a-knot), PchipInterpolator and Akima1DInterpolator
// compute, in O(n + m), with no dense matrix.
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
  Akima
};

// Fewer knots than the interpolant needs fall back to the highest order the knots allow:
// two knots give a straight line for every kind, three a parabola for the cubic spline.
// Requires n >= 2 and every query within [x[0], x[n-1]].
void Interpolate(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m);

// Reusable working memory, so that interpolating many joint axes allocates once.
struct InterpolationWorkspace
{
  std::vector<double> Slopes;               // (y[i+1] - y[i]) / (x[i+1] - x[i])
  std::vector<double> Derivatives;          // at the knots
  std::vector<double> Sub, Diagonal, Super; // tridiagonal system of the cubic spline
  std::vector<double> Extended;             // Akima's slopes with two extra on each side
  std::vector<double> AxisSlopes[3], AxisDerivatives[3], AxisRight[3];
  std::vector<double> Factors, Pivots; // elimination factors and reciprocal pivots
};

void Interpolate(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m, InterpolationWorkspace& workspace);

// The same for the three axes of a joint at once: the knots' abscissas are shared, so the
// cubic spline's tridiagonal matrix is factored once for the three right-hand sides.
// y[a] and values[a] are the knot values and the results of axis a.
void InterpolateAxes(Interpolant kind, const double* x, const double* const y[3], std::size_t n,
  const double* queries, double* const values[3], std::size_t m, InterpolationWorkspace& workspace);

} // namespace jitter

#endif
