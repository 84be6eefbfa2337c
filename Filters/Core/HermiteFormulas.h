// SPDX-License-Identifier: BSD-3-Clause
// The arithmetic of the piecewise-cubic interpolants, one knot or one interval at a time.
// The whole-array interpolants (Interpolants.cxx) and the streaming re-estimation of a
// recording (Reinterpolation.cxx) both build on these, so that the two give the same
// doubles: every operation and its order is SciPy's.
#ifndef HermiteFormulas_h
#define HermiteFormulas_h

#include <cmath>

namespace jitter
{
namespace formulas
{

inline double Sign(double v)
{
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

// Secant slope of the interval from (x0, y0) to (x1, y1).
inline double Slope(double x0, double x1, double y0, double y1)
{
  return (y1 - y0) / (x1 - x0);
}

// The straight line of an interval with the given slope at dx = query - x0.
inline double LineAt(double slope, double y0, double dx)
{
  return slope * dx + y0;
}

// The cubic Hermite piece of an interval of width h from its left value, the derivatives
// at both ends and its secant slope: SciPy's CubicHermiteSpline coefficients.
struct HermitePiece
{
  double Y0, D0, C1, C0; // y0 + d0 dx + c1 dx^2 + c0 dx^3
};

inline HermitePiece MakeHermitePiece(double h, double y0, double d0, double d1, double slope)
{
  const double t = (d0 + d1 - 2.0 * slope) / h;
  return { y0, d0, (slope - d0) / h - t, t / h };
}

// The piece at dx = query - x0, by Horner's rule.
inline double HermiteAt(const HermitePiece& piece, double dx)
{
  return ((piece.C0 * dx + piece.C1) * dx + piece.D0) * dx + piece.Y0;
}

// PCHIP inside: Fritsch-Carlson weighted harmonic mean of the slopes either side of a knot,
// 0 at an extremum or where either slope vanishes.
inline double PchipInterior(double hBefore, double hAfter, double before, double after)
{
  if (Sign(before) != Sign(after) || before == 0.0 || after == 0.0)
  {
    return 0.0;
  }
  const double w1 = 2.0 * hAfter + hBefore;
  const double w2 = hAfter + 2.0 * hBefore;
  return 1.0 / ((w1 / before + w2 / after) / (w1 + w2));
}

// PCHIP at an end: the one-sided three-point estimate with shape preservation. h0 and m0
// belong to the interval at the end, h1 and m1 to the one next to it.
inline double PchipEdge(double h0, double h1, double m0, double m1)
{
  const double estimate = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (Sign(estimate) != Sign(m0))
  {
    return 0.0;
  }
  if (Sign(m0) != Sign(m1) && std::fabs(estimate) > 3.0 * std::fabs(m0))
  {
    return 3.0 * m0;
  }
  return estimate;
}

// Akima's slopes beyond the ends continue the last two linearly: given the slope nearest
// the end and the one next to it, the next slope outwards.
inline double AkimaOutward(double nearest, double next)
{
  return 2.0 * nearest - next;
}

// Akima's weight sum at a knot, from the four slopes around it: s2 and s1 the second and
// first before the knot, a1 and a2 the first and second after it.
inline double AkimaWeights(double s2, double s1, double a1, double a2)
{
  return std::fabs(a2 - a1) + std::fabs(s1 - s2);
}

// The running maximum of the weight sums: what std::fmax gives here (the maximum starts
// at 0 and a NaN sum, from overflowing slopes, is passed over), without its library call.
inline double AkimaLargest(double largest, double weights)
{
  return weights > largest ? weights : largest;
}

// Akima 1970, classic weights: the derivative at a knot weighs its two neighbouring slopes
// by how much the slopes beyond them differ; where both weights are negligible against the
// largest weight sum of the whole axis, the mean of the outer slopes.
inline double AkimaDerivative(double s2, double s1, double a1, double a2, double largest)
{
  const double f1 = std::fabs(a2 - a1);
  const double f2 = std::fabs(s1 - s2);
  const double f12 = f1 + f2;
  return f12 > 1e-9 * largest ? (f1 * s1 + f2 * a1) / f12 : 0.5 * (a2 + s2);
}

// One row of the not-a-knot cubic spline's tridiagonal system for the knot derivatives s:
// Sub * s[i-1] + Diagonal * s[i] + Super * s[i+1] = Right.
struct SplineRow
{
  double Sub, Diagonal, Super, Right;
};

// Row i inside, from the knots i-1, i, i+1 and the slopes of the intervals either side.
inline SplineRow SplineInteriorRow(double x0, double x1, double x2, double before, double after)
{
  const double hPrevious = x1 - x0;
  const double hNext = x2 - x1;
  return { hNext, 2.0 * (hPrevious + hNext), hPrevious,
    3.0 * ((x2 - x1) * before + (x1 - x0) * after) };
}

// Row 0: the third derivative is continuous across x1.
inline SplineRow SplineFirstRow(double x0, double x1, double x2, double m0, double m1)
{
  const double h0 = x1 - x0;
  const double h1 = x2 - x1;
  const double span = x2 - x0;
  return { 0.0, h1, span, ((h0 + 2.0 * span) * h1 * m0 + h0 * h0 * m1) / span };
}

// The last row, from the last three knots and the last two slopes: the third derivative
// is continuous across the knot before the last.
inline SplineRow SplineLastRow(double x0, double x1, double x2, double before, double last)
{
  const double hLast = x2 - x1;
  const double hBefore = x1 - x0;
  const double span = x2 - x0;
  return { span, hBefore, 0.0,
    (hLast * hLast * before + (2.0 * span + hLast) * hBefore * last) / span };
}

// Derivatives of the not-a-knot spline on exactly three knots, the parabola through them:
// s0 + s1 = 2 m0;  h1 s0 + 2 (h0 + h1) s1 + h0 s2 = 3 (h0 m1 + h1 m0);  s1 + s2 = 2 m1.
inline void ParabolaDerivatives(double x0, double x1, double x2, double m0, double m1, double* d)
{
  const double h0 = x1 - x0;
  const double h1 = x2 - x1;
  const double b0 = 2.0 * m0;
  const double b1 = 3.0 * (h0 * m1 + h1 * m0);
  const double b2 = 2.0 * m1;
  // Substitute s0 = b0 - s1 and s2 = b2 - s1 into the middle row.
  d[1] = (b1 - h1 * b0 - h0 * b2) / (2.0 * (h0 + h1) - h1 - h0);
  d[0] = b0 - d[1];
  d[2] = b2 - d[1];
}

} // namespace formulas
} // namespace jitter

#endif
