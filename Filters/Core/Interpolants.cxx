// SPDX-License-Identifier: BSD-3-Clause
#include "Interpolants.h"

#include <cmath>

namespace jitter
{
namespace
{

double Sign(double v)
{
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

void ComputeSlopes(const double* x, const double* y, std::size_t n, std::vector<double>& slopes)
{
  slopes.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    slopes[i] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  }
}

// Walks the sorted queries and the knot intervals together: each query is evaluated on the
// interval [x[i], x[i+1]) that holds it. A query on a knot gets the knot's value exactly.
template<typename Evaluate>
void ForEachQuery(const double* x, const double* y, std::size_t n, const double* queries,
  double* values, std::size_t m, Evaluate evaluate)
{
  std::size_t i = 0;
  for (std::size_t q = 0; q < m; ++q)
  {
    while (i + 2 < n && queries[q] >= x[i + 1])
    {
      ++i;
    }
    values[q] = queries[q] == x[i + 1] ? y[i + 1] : evaluate(i, queries[q] - x[i]);
  }
}

void EvaluateLinear(const double* x, const double* y, std::size_t n, const double* queries,
  double* values, std::size_t m)
{
  ForEachQuery(x, y, n, queries, values, m,
    [&](std::size_t i, double dx)
    {
      const double slope = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
      return slope * dx + y[i];
    });
}

// A cubic Hermite piece per interval from the derivatives at the knots, with the
// coefficients SciPy's CubicHermiteSpline derives, evaluated by Horner's rule.
void EvaluateHermite(const double* x, const double* y, std::size_t n, const double* d,
  const std::vector<double>& slopes, const double* queries, double* values, std::size_t m)
{
  ForEachQuery(x, y, n, queries, values, m,
    [&](std::size_t i, double dx)
    {
      const double h = x[i + 1] - x[i];
      const double t = (d[i] + d[i + 1] - 2.0 * slopes[i]) / h;
      const double c0 = t / h;
      const double c1 = (slopes[i] - d[i]) / h - t;
      return ((c0 * dx + c1) * dx + d[i]) * dx + y[i];
    });
}

// First derivatives of the not-a-knot cubic spline on three knots: the parabola through
// them, s0 + s1 = 2 m0;  h1 s0 + 2 (h0 + h1) s1 + h0 s2 = 3 (h0 m1 + h1 m0);  s1 + s2 = 2 m1.
void ParabolaDerivatives(const double* x, InterpolationWorkspace& w)
{
  const std::vector<double>& slope = w.Slopes;
  std::vector<double>& d = w.Derivatives;
  d.resize(3);
  const double h0 = x[1] - x[0];
  const double h1 = x[2] - x[1];
  const double b0 = 2.0 * slope[0];
  const double b1 = 3.0 * (h0 * slope[1] + h1 * slope[0]);
  const double b2 = 2.0 * slope[1];
  // Substitute s0 = b0 - s1 and s2 = b2 - s1 into the middle row.
  d[1] = (b1 - h1 * b0 - h0 * b2) / (2.0 * (h0 + h1) - h1 - h0);
  d[0] = b0 - d[1];
  d[2] = b2 - d[1];
}

// PCHIP: Fritsch-Carlson weighted harmonic means inside, SciPy's one-sided three-point
// estimate with shape preservation at the ends (n >= 3).
void PchipDerivatives(const double* x, std::size_t n, InterpolationWorkspace& w)
{
  const std::vector<double>& m = w.Slopes;
  std::vector<double>& d = w.Derivatives;
  d.assign(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k)
  {
    const double before = m[k - 1];
    const double after = m[k];
    if (Sign(before) != Sign(after) || before == 0.0 || after == 0.0)
    {
      continue;
    }
    const double hBefore = x[k] - x[k - 1];
    const double hAfter = x[k + 1] - x[k];
    const double w1 = 2.0 * hAfter + hBefore;
    const double w2 = hAfter + 2.0 * hBefore;
    d[k] = 1.0 / ((w1 / before + w2 / after) / (w1 + w2));
  }
  auto edge = [](double h0, double h1, double m0, double m1)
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
  };
  d[0] = edge(x[1] - x[0], x[2] - x[1], m[0], m[1]);
  d[n - 1] = edge(x[n - 1] - x[n - 2], x[n - 2] - x[n - 3], m[n - 2], m[n - 3]);
}

// Akima 1970 with the classic weights: the slope at a knot weighs its two neighbouring
// secant slopes by how much the slopes beyond them differ (n >= 3).
void AkimaDerivatives(std::size_t n, InterpolationWorkspace& w)
{
  std::vector<double>& e = w.Extended; // e[i + 2] = slope of interval i
  e.resize(n + 3);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    e[i + 2] = w.Slopes[i];
  }
  e[1] = 2.0 * e[2] - e[3];
  e[0] = 2.0 * e[1] - e[2];
  e[n + 1] = 2.0 * e[n] - e[n - 1];
  e[n + 2] = 2.0 * e[n + 1] - e[n];
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    largest = std::fmax(largest, std::fabs(e[i + 3] - e[i + 2]) + std::fabs(e[i + 1] - e[i]));
  }
  std::vector<double>& d = w.Derivatives;
  d.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double f1 = std::fabs(e[i + 3] - e[i + 2]);
    const double f2 = std::fabs(e[i + 1] - e[i]);
    const double f12 = f1 + f2;
    // Where both weights vanish the slope is undefined: the mean of the outer slopes.
    d[i] = f12 > 1e-9 * largest ? (f1 * e[i + 1] + f2 * e[i + 2]) / f12 : 0.5 * (e[i + 3] + e[i]);
  }
}

// Not-a-knot cubic spline derivatives for 1 to 3 axes sharing the knots (n >= 4), from
// w.AxisSlopes into w.AxisDerivatives. The elimination factors and pivots of the Thomas
// algorithm depend on x alone, so its divisions are done once, and the right-hand sides
// of the axes run as independent chains. After the first elimination step every pivot is
// positive: the system needs no pivoting.
void CubicDerivativesAxes(const double* x, std::size_t n, int axes, InterpolationWorkspace& w)
{
  std::vector<double>& sub = w.Sub;
  std::vector<double>& diagonal = w.Diagonal;
  std::vector<double>& super = w.Super;
  sub.assign(n, 0.0);
  diagonal.assign(n, 0.0);
  super.assign(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const double hPrevious = x[i] - x[i - 1];
    const double hNext = x[i + 1] - x[i];
    sub[i] = hNext;
    diagonal[i] = 2.0 * (hPrevious + hNext);
    super[i] = hPrevious;
  }
  const double h0 = x[1] - x[0];
  const double h1 = x[2] - x[1];
  const double span0 = x[2] - x[0];
  diagonal[0] = h1;
  super[0] = span0;
  const double hLast = x[n - 1] - x[n - 2];
  const double hBefore = x[n - 2] - x[n - 3];
  const double spanLast = x[n - 1] - x[n - 3];
  sub[n - 1] = spanLast;
  diagonal[n - 1] = hBefore;

  std::vector<double>& factors = w.Factors;
  std::vector<double>& pivots = w.Pivots; // 1 / pivot
  factors.assign(n, 0.0);
  pivots.assign(n, 0.0);
  double pivot = diagonal[0];
  pivots[0] = 1.0 / pivot;
  for (std::size_t i = 1; i < n; ++i)
  {
    factors[i] = sub[i] * pivots[i - 1];
    pivot = diagonal[i] - factors[i] * super[i - 1];
    pivots[i] = 1.0 / pivot;
  }

  for (int a = 0; a < axes; ++a)
  {
    const std::vector<double>& slope = w.AxisSlopes[a];
    std::vector<double>& right = w.AxisRight[a];
    right.resize(n);
    // Not-a-knot: the third derivative is continuous across x[1] and across x[n-2].
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      right[i] = 3.0 * ((x[i + 1] - x[i]) * slope[i - 1] + (x[i] - x[i - 1]) * slope[i]);
    }
    right[0] = ((h0 + 2.0 * span0) * h1 * slope[0] + h0 * h0 * slope[1]) / span0;
    right[n - 1] =
      (hLast * hLast * slope[n - 3] + (2.0 * spanLast + hLast) * hBefore * slope[n - 2]) / spanLast;
  }
  double* r[3] = { w.AxisRight[0].data(), w.AxisRight[1].data(), w.AxisRight[2].data() };
  for (std::size_t i = 1; i < n; ++i)
  {
    const double f = factors[i];
    for (int a = 0; a < axes; ++a)
    {
      r[a][i] -= f * r[a][i - 1];
    }
  }
  for (int a = 0; a < axes; ++a)
  {
    r[a][n - 1] *= pivots[n - 1];
  }
  for (std::size_t i = n - 1; i-- > 0;)
  {
    for (int a = 0; a < axes; ++a)
    {
      r[a][i] = (r[a][i] - super[i] * r[a][i + 1]) * pivots[i];
    }
  }
  for (int a = 0; a < axes; ++a)
  {
    w.AxisDerivatives[a].swap(w.AxisRight[a]);
  }
}

} // namespace

void InterpolateAxes(Interpolant kind, const double* x, const double* const y[3], std::size_t n,
  const double* queries, double* const values[3], std::size_t m, InterpolationWorkspace& workspace)
{
  if (kind != Interpolant::CubicNotAKnot || n < 4)
  {
    for (int a = 0; a < 3; ++a)
    {
      Interpolate(kind, x, y[a], n, queries, values[a], m, workspace);
    }
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    ComputeSlopes(x, y[a], n, workspace.AxisSlopes[a]);
  }
  CubicDerivativesAxes(x, n, 3, workspace);
  for (int a = 0; a < 3; ++a)
  {
    EvaluateHermite(x, y[a], n, workspace.AxisDerivatives[a].data(), workspace.AxisSlopes[a],
      queries, values[a], m);
  }
}

void Interpolate(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m, InterpolationWorkspace& workspace)
{
  if (kind == Interpolant::Linear || n < 3)
  {
    EvaluateLinear(x, y, n, queries, values, m);
    return;
  }
  if (kind == Interpolant::CubicNotAKnot && n >= 4)
  {
    ComputeSlopes(x, y, n, workspace.AxisSlopes[0]);
    CubicDerivativesAxes(x, n, 1, workspace);
    EvaluateHermite(
      x, y, n, workspace.AxisDerivatives[0].data(), workspace.AxisSlopes[0], queries, values, m);
    return;
  }
  ComputeSlopes(x, y, n, workspace.Slopes);
  switch (kind)
  {
    case Interpolant::CubicNotAKnot:
      ParabolaDerivatives(x, workspace);
      break;
    case Interpolant::Pchip:
      PchipDerivatives(x, n, workspace);
      break;
    case Interpolant::Akima:
      AkimaDerivatives(n, workspace);
      break;
    case Interpolant::Linear:
      break;
  }
  EvaluateHermite(x, y, n, workspace.Derivatives.data(), workspace.Slopes, queries, values, m);
}

void Interpolate(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m)
{
  InterpolationWorkspace workspace;
  Interpolate(kind, x, y, n, queries, values, m, workspace);
}

} // namespace jitter
