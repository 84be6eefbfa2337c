// SPDX-License-Identifier: BSD-3-Clause
#include "Interpolants.h"

#include "HermiteFormulas.h"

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
    [&](std::size_t i, double dx) { return LinearValue(x[i], x[i + 1], y[i], y[i + 1], dx); });
}

void EvaluateHermite(const double* x, const double* y, std::size_t n, const double* d,
  const std::vector<double>& slopes, const double* queries, double* values, std::size_t m)
{
  ForEachQuery(x, y, n, queries, values, m,
    [&](std::size_t i, double dx)
    { return HermiteValue(x[i + 1] - x[i], y[i], d[i], d[i + 1], slopes[i], dx); });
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
    largest = std::fmax(largest, AkimaWeights(e[i], e[i + 1], e[i + 2], e[i + 3]));
  }
  std::vector<double>& d = w.Derivatives;
  d.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    d[i] = AkimaDerivative(e[i], e[i + 1], e[i + 2], e[i + 3], largest);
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
  // The matrix is the same for every axis; the right-hand sides are filled below.
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const SplineRow row = SplineInteriorRow(x[i - 1], x[i], x[i + 1], 0.0, 0.0);
    sub[i] = row.Sub;
    diagonal[i] = row.Diagonal;
    super[i] = row.Super;
  }
  const SplineRow first = SplineFirstRow(x[0], x[1], x[2], 0.0, 0.0);
  diagonal[0] = first.Diagonal;
  super[0] = first.Super;
  const SplineRow last = SplineLastRow(x[n - 3], x[n - 2], x[n - 1], 0.0, 0.0);
  sub[n - 1] = last.Sub;
  diagonal[n - 1] = last.Diagonal;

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
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      right[i] = SplineInteriorRow(x[i - 1], x[i], x[i + 1], slope[i - 1], slope[i]).Right;
    }
    right[0] = SplineFirstRow(x[0], x[1], x[2], slope[0], slope[1]).Right;
    right[n - 1] = SplineLastRow(x[n - 3], x[n - 2], x[n - 1], slope[n - 3], slope[n - 2]).Right;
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
