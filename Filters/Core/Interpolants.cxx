// SPDX-License-Identifier: BSD-3-Clause
#include "Interpolants.h"

#include "HermiteFormulas.h"
#include "Interp1dFormulas.h"

#include <cmath>

namespace jitter
{
namespace
{

using namespace formulas;

void ComputeSlopes(const double* x, const double* y, std::size_t n, std::vector<double>& slopes)
{
  slopes.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    slopes[i] = Slope(x[i], x[i + 1], y[i], y[i + 1]);
  }
}

// Walks the sorted queries and the knot intervals together: each query is evaluated on the
// interval [x[i], x[i+1]) that holds it, as evaluate(i, query). A query on a knot gets the
// knot's value exactly.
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
    values[q] = queries[q] == x[i + 1] ? y[i + 1] : evaluate(i, queries[q]);
  }
}

void EvaluateLinear(const double* x, const double* y, std::size_t n, const double* queries,
  double* values, std::size_t m)
{
  ForEachQuery(x, y, n, queries, values, m,
    [&](std::size_t i, double v)
    { return LineAt(Slope(x[i], x[i + 1], y[i], y[i + 1]), y[i], v - x[i]); });
}

void EvaluateHermite(const double* x, const double* y, std::size_t n, const double* d,
  const std::vector<double>& slopes, const double* queries, double* values, std::size_t m)
{
  ForEachQuery(x, y, n, queries, values, m,
    [&](std::size_t i, double v)
    {
      return HermiteAt(
        MakeHermitePiece(x[i + 1] - x[i], y[i], d[i], d[i + 1], slopes[i]), v - x[i]);
    });
}

void EvaluateTwoKnot(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m)
{
  ForEachQuery(x, y, n, queries, values, m,
    [&](std::size_t i, double v) { return TwoKnotValue(kind, x[i], x[i + 1], y[i], y[i + 1], v); });
}

void ParabolaDerivatives(const double* x, InterpolationWorkspace& w)
{
  w.Derivatives.resize(3);
  formulas::ParabolaDerivatives(x[0], x[1], x[2], w.Slopes[0], w.Slopes[1], w.Derivatives.data());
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
    d[k] = PchipInterior(x[k] - x[k - 1], x[k + 1] - x[k], m[k - 1], m[k]);
  }
  d[0] = PchipEdge(x[1] - x[0], x[2] - x[1], m[0], m[1]);
  d[n - 1] = PchipEdge(x[n - 1] - x[n - 2], x[n - 2] - x[n - 3], m[n - 2], m[n - 3]);
}

// Akima 1970 with the classic weights (n >= 3); the slopes are continued two intervals
// beyond each end.
void AkimaDerivatives(std::size_t n, InterpolationWorkspace& w)
{
  std::vector<double>& e = w.Extended; // e[i + 2] = slope of interval i
  e.resize(n + 3);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    e[i + 2] = w.Slopes[i];
  }
  e[1] = AkimaOutward(e[2], e[3]);
  e[0] = AkimaOutward(e[1], e[2]);
  e[n + 1] = AkimaOutward(e[n], e[n - 1]);
  e[n + 2] = AkimaOutward(e[n + 1], e[n]);
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    largest = AkimaLargest(largest, AkimaWeights(e[i], e[i + 1], e[i + 2], e[i + 3]));
  }
  std::vector<double>& d = w.Derivatives;
  d.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    d[i] = AkimaDerivative(e[i], e[i + 1], e[i + 2], e[i + 3], largest);
  }
}

// Not-a-knot cubic spline derivatives (n >= 4), from w.Slopes into w.Derivatives, by the
// Thomas algorithm with reciprocal pivots. After the first elimination step every pivot
// is positive: the system needs no pivoting.
void CubicDerivatives(const double* x, std::size_t n, InterpolationWorkspace& w)
{
  const std::vector<double>& slope = w.Slopes;
  std::vector<double>& super = w.Super;
  std::vector<double>& pivots = w.Pivots; // 1 / pivot
  std::vector<double>& r = w.Derivatives; // right-hand side, then the solution
  super.assign(n, 0.0);
  pivots.assign(n, 0.0);
  r.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const SplineRow row =
      i == 0       ? SplineFirstRow(x[0], x[1], x[2], slope[0], slope[1])
      : i + 1 == n ? SplineLastRow(x[n - 3], x[n - 2], x[n - 1], slope[n - 3], slope[n - 2])
                   : SplineInteriorRow(x[i - 1], x[i], x[i + 1], slope[i - 1], slope[i]);
    super[i] = row.Super;
    r[i] = row.Right;
    if (i == 0)
    {
      pivots[0] = 1.0 / row.Diagonal;
      continue;
    }
    const double factor = row.Sub * pivots[i - 1];
    pivots[i] = 1.0 / (row.Diagonal - factor * super[i - 1]);
    r[i] = r[i] - factor * r[i - 1];
  }
  r[n - 1] *= pivots[n - 1];
  for (std::size_t i = n - 1; i-- > 0;)
  {
    r[i] = (r[i] - super[i] * r[i + 1]) * pivots[i];
  }
}

} // namespace

// make_interp_spline(k=2): the coefficients from the collocation system, which is
// tridiagonal (each site meets three B-splines), by the Thomas algorithm like the cubic
// spline's, factorized once for every axis; then each query from the three B-splines of
// its knot span, found once for every axis.
void InterpolateQuadratic(const double* x, std::size_t n, const double* y, std::size_t stride,
  std::size_t axes, const double* queries, double* values, std::size_t m, InterpolationWorkspace& w)
{
  if (n < 3)
  {
    // Two sites: the straight line between them, as Interpolate() falls back for every
    // kind (SciPy refuses fewer than three).
    for (std::size_t q = 0; q < m; ++q)
    {
      for (std::size_t a = 0; a < axes; ++a)
      {
        values[q * stride + a] =
          LineAt(Slope(x[0], x[1], y[a], y[stride + a]), y[a], queries[q] - x[0]);
      }
    }
    return;
  }
  const auto site = [x](std::size_t i) { return x[i]; };
  const auto knot = [&](std::size_t j) { return QuadraticKnot(site, n, j); };
  // One pass makes each row, eliminates it and carries every axis's right-hand side along;
  // a second substitutes back. Every element is written before it is read: the vectors are
  // resized, not cleared (the workspace serves many joints).
  std::vector<double>& super = w.Super;
  std::vector<double>& pivots = w.Pivots; // 1 / pivot
  std::vector<double>& c = w.Derivatives; // right-hand sides, then the coefficients
  super.resize(n);
  pivots.resize(n);
  c.resize(n * axes);
  for (std::size_t i = 0; i < n; ++i)
  {
    const QuadraticRow row = QuadraticCollocationRow(site, knot, i, n);
    super[i] = row.Super;
    if (i == 0)
    {
      pivots[0] = 1.0 / row.Diagonal;
      for (std::size_t a = 0; a < axes; ++a)
      {
        c[a] = y[a];
      }
      continue;
    }
    const double factor = row.Sub * pivots[i - 1];
    pivots[i] = 1.0 / (row.Diagonal - factor * super[i - 1]);
    for (std::size_t a = 0; a < axes; ++a)
    {
      c[i * axes + a] = y[i * stride + a] - factor * c[(i - 1) * axes + a];
    }
  }
  for (std::size_t a = 0; a < axes; ++a)
  {
    c[(n - 1) * axes + a] *= pivots[n - 1];
  }
  for (std::size_t i = n - 1; i-- > 0;)
  {
    for (std::size_t a = 0; a < axes; ++a)
    {
      c[i * axes + a] = (c[i * axes + a] - super[i] * c[(i + 1) * axes + a]) * pivots[i];
    }
  }
  std::size_t k = 0;
  for (std::size_t q = 0; q < m; ++q)
  {
    const double v = queries[q];
    while (k + 2 < n && v >= x[k + 1])
    {
      ++k;
    }
    if (v == x[k + 1])
    {
      for (std::size_t a = 0; a < axes; ++a)
      {
        values[q * stride + a] = y[(k + 1) * stride + a];
      }
      continue;
    }
    const std::size_t j = QuadraticQuerySpan(knot, k, n, v);
    double b[3];
    QuadraticBasis(knot, j, v, b);
    for (std::size_t a = 0; a < axes; ++a)
    {
      values[q * stride + a] =
        QuadraticValue(c[(j - 2) * axes + a], c[(j - 1) * axes + a], c[j * axes + a], b);
    }
  }
}

void Interpolate(Interpolant kind, const double* x, const double* y, std::size_t n,
  const double* queries, double* values, std::size_t m, InterpolationWorkspace& workspace)
{
  if (IsTwoKnotKind(kind))
  {
    EvaluateTwoKnot(kind, x, y, n, queries, values, m);
    return;
  }
  if (kind == Interpolant::Linear || n < 3)
  {
    EvaluateLinear(x, y, n, queries, values, m);
    return;
  }
  if (kind == Interpolant::Quadratic)
  {
    InterpolateQuadratic(x, n, y, 1, 1, queries, values, m, workspace);
    return;
  }
  ComputeSlopes(x, y, n, workspace.Slopes);
  switch (kind)
  {
    case Interpolant::CubicNotAKnot:
      if (n >= 4)
      {
        CubicDerivatives(x, n, workspace);
      }
      else
      {
        ParabolaDerivatives(x, workspace);
      }
      break;
    case Interpolant::Pchip:
      PchipDerivatives(x, n, workspace);
      break;
    case Interpolant::Akima:
      AkimaDerivatives(n, workspace);
      break;
    default:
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
