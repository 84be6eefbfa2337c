// SPDX-License-Identifier: BSD-3-Clause
#include "Reinterpolation.h"

#include "HermiteFormulas.h"
#include "Interp1dFormulas.h"
#include "JitterTypes.h"
#include "Labels.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace jitter
{
namespace
{

using namespace formulas;
using Index = std::ptrdiff_t;

// The number of knots is known only once the pass is over.
constexpr std::size_t Unbounded = std::numeric_limits<std::size_t>::max();

struct Recording
{
  const double* Times;
  std::size_t Joints; // of the labels' rows
  PositionRows Positions;
  const std::uint8_t* Labels;

  double* At(std::size_t pose, std::size_t joint) const { return this->Positions.At(pose, joint); }
};

// The last Size knots of one joint (their poses), and whether the interval that each
// starts holds samples to estimate.
template<std::size_t Size>
class KnotRing
{
  static_assert((Size & (Size - 1)) == 0, "the ring's size is a power of two");

public:
  static constexpr std::size_t Capacity = Size;
  std::size_t Count() const { return this->Seen; }
  std::size_t Pose(std::size_t knot) const { return this->Poses[knot & (Size - 1)]; }
  bool HasQueries(std::size_t knot) const { return this->Flags[knot & (Size - 1)]; }
  void Add(std::size_t pose)
  {
    this->Poses[this->Seen & (Size - 1)] = pose;
    this->Flags[this->Seen & (Size - 1)] = false;
    ++this->Seen;
  }
  // A sample to estimate after the newest knot; one before any knot has nothing to its left.
  void MarkQuery()
  {
    if (this->Seen > 0)
    {
      this->Flags[(this->Seen - 1) & (Size - 1)] = true;
    }
  }

private:
  std::size_t Seen = 0;
  std::size_t Poses[Size];
  bool Flags[Size];
};

// Writes value(axis, query - left knot's time, query) to the samples between two knots
// (each one to estimate or missing).
template<typename Value>
void WriteInterval(const Recording& recording, std::size_t joint, std::size_t leftPose,
  std::size_t rightPose, Value value)
{
  const double x0 = recording.Times[leftPose];
  for (std::size_t q = leftPose + 1; q < rightPose; ++q)
  {
    if (!IsInterpolated(recording.Labels[q * recording.Joints + joint]))
    {
      continue;
    }
    const double t = recording.Times[q];
    const double dx = t - x0;
    double* target = recording.At(q, joint);
    for (int a = 0; a < 3; ++a)
    {
      const double estimate = value(a, dx, t);
      if (std::isfinite(estimate))
      {
        target[a] = estimate;
      }
    }
  }
}

// Reads one joint's knots by their index in the joint's knot sequence.
template<typename Ring>
struct KnotReader
{
  const Recording& Data;
  const Ring& Knots;
  std::size_t Joint;

  double X(std::size_t knot) const { return this->Data.Times[this->Knots.Pose(knot)]; }
  double Y(std::size_t knot, int a) const
  {
    return this->Data.At(this->Knots.Pose(knot), this->Joint)[a];
  }
  double SlopeOf(std::size_t knot, int a) const
  {
    return Slope(this->X(knot), this->X(knot + 1), this->Y(knot, a), this->Y(knot + 1, a));
  }
  void Line(std::size_t k) const
  {
    double slope[3];
    double y0[3];
    for (int a = 0; a < 3; ++a)
    {
      y0[a] = this->Y(k, a);
      slope[a] = this->SlopeOf(k, a);
    }
    WriteInterval(this->Data, this->Joint, this->Knots.Pose(k), this->Knots.Pose(k + 1),
      [&](int a, double dx, double) { return LineAt(slope[a], y0[a], dx); });
  }
  // Interval k of a kind that depends on its two knots only.
  void TwoKnot(Interpolant kind, std::size_t k) const
  {
    const double x0 = this->X(k);
    const double x1 = this->X(k + 1);
    double y0[3];
    double y1[3];
    for (int a = 0; a < 3; ++a)
    {
      y0[a] = this->Y(k, a);
      y1[a] = this->Y(k + 1, a);
    }
    WriteInterval(this->Data, this->Joint, this->Knots.Pose(k), this->Knots.Pose(k + 1),
      [&](int a, double, double t) { return TwoKnotValue(kind, x0, x1, y0[a], y1[a], t); });
  }
  // The Hermite piece of interval k from the derivatives at its ends and its slope, per
  // axis; its coefficients are made once for all the interval's samples.
  void Hermite(std::size_t k, const double* left, const double* right, const double* slope) const
  {
    const double h = this->X(k + 1) - this->X(k);
    HermitePiece piece[3];
    for (int a = 0; a < 3; ++a)
    {
      piece[a] = MakeHermitePiece(h, this->Y(k, a), left[a], right[a], slope[a]);
    }
    WriteInterval(this->Data, this->Joint, this->Knots.Pose(k), this->Knots.Pose(k + 1),
      [&](int a, double dx, double) { return HermiteAt(piece[a], dx); });
  }
};

// Akima's threshold: the largest weight sum of each axis over all the joint's knots, the
// slopes continued two intervals beyond each end.
class AkimaLargestStream
{
public:
  explicit AkimaLargestStream(std::size_t joint)
    : Joint(joint)
  {
  }

  void Query() {}

  void Knot(const Recording& data, std::size_t pose)
  {
    if (this->Seen > 0)
    {
      const double x0 = data.Times[this->Last];
      const double x1 = data.Times[pose];
      const double* y0 = data.At(this->Last, this->Joint);
      const double* y1 = data.At(pose, this->Joint);
      for (int a = 0; a < 3; ++a)
      {
        this->Push(a, Slope(x0, x1, y0[a], y1[a]));
      }
    }
    this->Last = pose;
    ++this->Seen;
    if (this->Seen == 3)
    {
      // Slopes 0 and 1 are known: continue them to slopes -1 and -2.
      for (int a = 0; a < 3; ++a)
      {
        double* h = this->History[a];
        h[1] = AkimaOutward(h[2], h[3]);
        h[0] = AkimaOutward(h[1], h[2]);
        this->Weigh(a);
      }
    }
    else if (this->Seen > 3)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Weigh(a);
      }
    }
  }

  void Finish(const Recording&)
  {
    if (this->Seen < 3)
    {
      return;
    }
    for (int step = 0; step < 2; ++step)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Push(a, AkimaOutward(this->History[a][3], this->History[a][2]));
        this->Weigh(a);
      }
    }
  }

  const double* Largest() const { return this->Maximum; }

private:
  // History[a] holds the four slopes around the knot being weighed, oldest first.
  void Push(int a, double slope)
  {
    double* h = this->History[a];
    h[0] = h[1];
    h[1] = h[2];
    h[2] = h[3];
    h[3] = slope;
  }
  void Weigh(int a)
  {
    const double* h = this->History[a];
    this->Maximum[a] = AkimaLargest(this->Maximum[a], AkimaWeights(h[0], h[1], h[2], h[3]));
  }

  std::size_t Joint;
  std::size_t Seen = 0;
  std::size_t Last = 0;
  double History[3][4] = {};
  double Maximum[3] = { 0.0, 0.0, 0.0 };
};

// Linear, PCHIP, Akima and the two-knot kinds: the estimates of an interval depend on its
// two knots and on `Ahead` knots after and as many before it, so each is evaluated as soon
// as those have come, and only the last few knots are kept.
template<Interpolant Kind>
class LocalStream
{
  static constexpr std::size_t Ahead = Kind == Interpolant::Pchip   ? 1
                                       : Kind == Interpolant::Akima ? 2
                                                                    : 0;
  using Ring = KnotRing<8>;

public:
  LocalStream(std::size_t joint, const double* largest)
    : Joint(joint)
  {
    if (largest)
    {
      std::copy_n(largest, 3, this->Largest);
    }
  }

  void Query() { this->Knots.MarkQuery(); }

  void Knot(const Recording& data, std::size_t pose)
  {
    this->Knots.Add(pose);
    while (this->Next + 2 + Ahead <= this->Knots.Count())
    {
      if (this->Knots.HasQueries(this->Next))
      {
        this->Evaluate(data, this->Next, Unbounded);
      }
      ++this->Next;
    }
  }

  void Finish(const Recording& data)
  {
    const std::size_t total = this->Knots.Count();
    for (; this->Next + 1 < total; ++this->Next)
    {
      if (this->Knots.HasQueries(this->Next))
      {
        this->Evaluate(data, this->Next, total);
      }
    }
  }

private:
  // Interval k, of `total` knots (Unbounded while more are to come).
  void Evaluate(const Recording& data, std::size_t k, std::size_t total) const
  {
    const KnotReader<Ring> knots{ data, this->Knots, this->Joint };
    if constexpr (IsTwoKnotKind(Kind))
    {
      knots.TwoKnot(Kind, k);
      return;
    }
    if (Kind == Interpolant::Linear || total < 3)
    {
      knots.Line(k);
      return;
    }
    double left[3];
    double right[3];
    double slope[3];
    for (int a = 0; a < 3; ++a)
    {
      if (Kind == Interpolant::Pchip)
      {
        PchipAt(knots, k, total, a, left[a], right[a], slope[a]);
      }
      else
      {
        this->AkimaAt(knots, k, total, a, left[a], right[a], slope[a]);
      }
    }
    knots.Hermite(k, left, right, slope);
  }

  // PCHIP's derivatives at knots k and k + 1, and the slope of interval k, from the
  // slopes of intervals k-1 .. k+1 (those that exist).
  static void PchipAt(const KnotReader<Ring>& knots, std::size_t k, std::size_t total, int a,
    double& left, double& right, double& slope)
  {
    const double x1 = knots.X(k);
    const double x2 = knots.X(k + 1);
    slope = knots.SlopeOf(k, a);
    const bool first = k == 0;
    const bool last = k + 2 == total; // knot k + 1 is the last
    const double before = first ? 0.0 : knots.SlopeOf(k - 1, a);
    const double after = last ? 0.0 : knots.SlopeOf(k + 1, a);
    const double x0 = first ? 0.0 : knots.X(k - 1);
    const double x3 = last ? 0.0 : knots.X(k + 2);
    left = first ? PchipEdge(x2 - x1, x3 - x2, slope, after)
                 : PchipInterior(x1 - x0, x2 - x1, before, slope);
    right = last ? PchipEdge(x2 - x1, x1 - x0, slope, before)
                 : PchipInterior(x2 - x1, x3 - x2, slope, after);
  }

  // Akima's derivatives at knots k and k + 1, from the slopes of intervals k-2 .. k+2,
  // continued beyond the ends as the whole-array interpolant does.
  void AkimaAt(const KnotReader<Ring>& knots, std::size_t k, std::size_t total, int a, double& left,
    double& right, double& slope) const
  {
    const Index lo = static_cast<Index>(k) - 2;
    const Index hi = static_cast<Index>(k) + 2;
    const Index last = total == Unbounded ? hi : static_cast<Index>(total) - 2; // last slope
    double s[5];
    auto at = [&](Index i) -> double& { return s[i - lo]; };
    for (Index i = std::max<Index>(lo, 0); i <= std::min(hi, last); ++i)
    {
      at(i) = knots.SlopeOf(static_cast<std::size_t>(i), a);
    }
    if (lo <= -1)
    {
      at(-1) = AkimaOutward(at(0), at(1));
    }
    if (lo <= -2)
    {
      at(-2) = AkimaOutward(at(-1), at(0));
    }
    if (hi >= last + 1)
    {
      at(last + 1) = AkimaOutward(at(last), at(last - 1));
    }
    if (hi >= last + 2)
    {
      at(last + 2) = AkimaOutward(at(last + 1), at(last));
    }
    left = AkimaDerivative(s[0], s[1], s[2], s[3], this->Largest[a]);
    right = AkimaDerivative(s[1], s[2], s[3], s[4], this->Largest[a]);
    slope = s[2];
  }

  std::size_t Joint;
  double Largest[3] = { 0.0, 0.0, 0.0 };
  Ring Knots;
  std::size_t Next = 0; // the first interval not evaluated yet
};

// A tridiagonal system with three right-hand sides (one per axis), eliminated row by row
// as its rows come (the forward pass of the Thomas algorithm), its last Size rows kept for
// back-substitutions from any of them.
template<std::size_t Size>
class EliminatedRows
{
  static_assert((Size & (Size - 1)) == 0, "the number of rows kept is a power of two");
  static constexpr std::size_t Mask = Size - 1;

public:
  std::size_t Count() const { return this->Rows; }

  // Row i (the next one): sub * u[i-1] + diagonal * u[i] + super * u[i+1] = right.
  void Eliminate(std::size_t i, double sub, double diagonal, double super, const double* right)
  {
    const std::size_t slot = i & Mask;
    if (i == 0)
    {
      this->PivotInverse[slot] = 1.0 / diagonal;
      for (int a = 0; a < 3; ++a)
      {
        this->Right[slot][a] = right[a];
      }
    }
    else
    {
      const std::size_t previous = (i - 1) & Mask;
      const double factor = sub * this->PivotInverse[previous];
      const double pivot = diagonal - factor * this->Super[previous];
      this->PivotInverse[slot] = 1.0 / pivot;
      for (int a = 0; a < 3; ++a)
      {
        this->Right[slot][a] = right[a] - factor * this->Right[previous][a];
      }
    }
    this->Super[slot] = super;
    this->Rows = i + 1;
  }

  // How much of the unknown after `row` reaches the unknown of `row` in the
  // back-substitution.
  double Ratio(std::size_t row) const
  {
    return std::fabs(this->Super[row & Mask] * this->PivotInverse[row & Mask]);
  }

  // The unknowns of rows lo .. hi (hi <= from), substituted back from row `from`, the unknown
  // after it taken as 0 (exact when `from` is the last row, whose super is 0).
  void Solve(std::size_t from, std::size_t lo, std::size_t hi, double (*out)[3]) const
  {
    double u[3];
    for (int a = 0; a < 3; ++a)
    {
      u[a] = this->Right[from & Mask][a] * this->PivotInverse[from & Mask];
    }
    for (std::size_t i = from + 1; i-- > lo;)
    {
      if (i < from)
      {
        const std::size_t slot = i & Mask;
        for (int a = 0; a < 3; ++a)
        {
          u[a] = (this->Right[slot][a] - this->Super[slot] * u[a]) * this->PivotInverse[slot];
        }
      }
      if (i <= hi)
      {
        std::copy_n(u, 3, out[i - lo]);
      }
    }
  }

private:
  std::size_t Rows = 0;
  double PivotInverse[Size];
  double Super[Size];
  double Right[Size][3];
};

// The not-a-knot spline. Its tridiagonal system (one row per knot) is eliminated as the
// knots come, exactly as the whole solve does; what is left per artifact is the
// back-substitution, s[i] = (r[i] - Super[i] s[i+1]) / pivot[i], from the newest row down.
// Each step multiplies what the unknown rest contributes by Super[i] / pivot[i], which is
// below 1/2 from row 2 on (the pivots grow with the diagonal), so an interval is evaluated
// once that factor, multiplied over the rows after it, is below 2^-60; near the end of the
// recording the back-substitution starts at the last row, as the whole solve's does.
class SplineStream
{
  using Ring = KnotRing<64>;

public:
  SplineStream(std::size_t joint, const double*)
    : Joint(joint)
  {
  }

  void Query() { this->Knots.MarkQuery(); }

  void Knot(const Recording& data, std::size_t pose)
  {
    this->Knots.Add(pose);
    const std::size_t count = this->Knots.Count();
    const KnotReader<Ring> knots{ data, this->Knots, this->Joint };
    if (count >= 2)
    {
      // The slope of the newest interval, kept for the next row too.
      for (int a = 0; a < 3; ++a)
      {
        this->Slopes[0][a] = this->Slopes[1][a];
        this->Slopes[1][a] = knots.SlopeOf(count - 2, a);
      }
    }
    if (count == 3)
    {
      SplineRow first[3];
      SplineRow second[3];
      for (int a = 0; a < 3; ++a)
      {
        first[a] = SplineFirstRow(
          knots.X(0), knots.X(1), knots.X(2), this->Slopes[0][a], this->Slopes[1][a]);
        second[a] = SplineInteriorRow(
          knots.X(0), knots.X(1), knots.X(2), this->Slopes[0][a], this->Slopes[1][a]);
      }
      this->Eliminate(0, first);
      this->Eliminate(1, second);
    }
    else if (count > 3)
    {
      const std::size_t i = count - 2;
      SplineRow row[3];
      for (int a = 0; a < 3; ++a)
      {
        row[a] = SplineInteriorRow(
          knots.X(i - 1), knots.X(i), knots.X(i + 1), this->Slopes[0][a], this->Slopes[1][a]);
      }
      this->Eliminate(i, row);
    }
    // Evaluate what no longer depends on the rest; the ring must not drop the knots of an
    // interval still to evaluate.
    while (this->Next + 1 < count)
    {
      if (this->Knots.HasQueries(this->Next))
      {
        if (count < this->Next + Ring::Capacity && !this->Settled(this->Next))
        {
          break;
        }
        this->Evaluate(knots, this->Next, this->System.Count() - 1);
      }
      ++this->Next;
    }
  }

  void Finish(const Recording& data)
  {
    const std::size_t total = this->Knots.Count();
    const KnotReader<Ring> knots{ data, this->Knots, this->Joint };
    if (total >= 4)
    {
      SplineRow last[3];
      for (int a = 0; a < 3; ++a)
      {
        last[a] = SplineLastRow(knots.X(total - 3), knots.X(total - 2), knots.X(total - 1),
          this->Slopes[0][a], this->Slopes[1][a]);
      }
      this->Eliminate(total - 1, last);
    }
    for (; this->Next + 1 < total; ++this->Next)
    {
      if (!this->Knots.HasQueries(this->Next))
      {
        continue;
      }
      if (total >= 4)
      {
        this->Evaluate(knots, this->Next, total - 1);
      }
      else if (total == 3)
      {
        // Three knots: the parabola through them.
        double d[3][3];
        for (int a = 0; a < 3; ++a)
        {
          ParabolaDerivatives(
            knots.X(0), knots.X(1), knots.X(2), knots.SlopeOf(0, a), knots.SlopeOf(1, a), d[a]);
        }
        const std::size_t k = this->Next;
        const double left[3] = { d[0][k], d[1][k], d[2][k] };
        const double right[3] = { d[0][k + 1], d[1][k + 1], d[2][k + 1] };
        const double slope[3] = { knots.SlopeOf(k, 0), knots.SlopeOf(k, 1), knots.SlopeOf(k, 2) };
        knots.Hermite(k, left, right, slope);
      }
      else
      {
        knots.Line(this->Next);
      }
    }
  }

private:
  void Eliminate(std::size_t i, const SplineRow* row)
  {
    const double right[3] = { row[0].Right, row[1].Right, row[2].Right };
    this->System.Eliminate(i, row[0].Sub, row[0].Diagonal, row[0].Super, right);
  }

  double Ratio(std::size_t row) const { return this->System.Ratio(row); }

  // Whether the rows eliminated so far decide the derivatives of interval k to within
  // 2^-60 of the next one's. Only once the recording has at least four knots: with three
  // the spline is a parabola, found at the end.
  bool Settled(std::size_t k)
  {
    static const double Negligible = std::ldexp(1.0, -60);
    const std::size_t rows = this->System.Count();
    const std::size_t newest = rows - 1;
    if (rows < 3 || newest < k + 1)
    {
      return false;
    }
    if (this->ProductOf != k)
    {
      this->ProductOf = k;
      this->Product = k == 0 ? std::fmax(1.0, this->Ratio(0)) : 1.0;
      this->ProductTo = k;
    }
    for (; this->ProductTo < newest; ++this->ProductTo)
    {
      this->Product *= this->Ratio(this->ProductTo + 1);
    }
    return this->Product <= Negligible;
  }

  // Interval k from the back-substitution started at row `from` (its next derivative
  // taken as 0 unless `from` is the last row, whose Super is 0).
  void Evaluate(const KnotReader<Ring>& knots, std::size_t k, std::size_t from) const
  {
    double d[2][3]; // the derivatives at knots k and k + 1
    this->System.Solve(from, k, k + 1, d);
    const double slope[3] = { knots.SlopeOf(k, 0), knots.SlopeOf(k, 1), knots.SlopeOf(k, 2) };
    knots.Hermite(k, d[0], d[1], slope);
  }

  std::size_t Joint;
  Ring Knots;
  std::size_t Next = 0;     // the first interval not evaluated yet
  double Slopes[2][3] = {}; // the slopes of the two newest intervals, per axis
  EliminatedRows<Ring::Capacity> System;
  // The product of the ratios of rows k+1 .. ProductTo for interval ProductOf.
  std::size_t ProductOf = Unbounded;
  std::size_t ProductTo = 0;
  double Product = 1.0;
};

// The interpolating quadratic B-spline (SciPy's make_interp_spline, k=2): its collocation
// system is tridiagonal, one row per knot, and is eliminated as the knots come, row for
// row as the whole solve (InterpolateQuadratic()) does. A row is made once the knots its
// B-splines span are known to be midpoints, not the repeated end knots. What is left per
// artifact is the back-substitution, c[i] = (r[i] - Super[i] c[i+1]) / pivot[i], from the
// newest row down to the coefficients of the artifact's interval: it is evaluated once
// what the rows not yet eliminated could change there, the product of Super[i] / pivot[i]
// over the rows between, is below 2^-60 of it, or before the ring drops a knot it needs;
// the rest waits for the end, where the back-substitution starts at the last row, as the
// whole solve's does.
class QuadraticStream
{
  using Ring = KnotRing<128>;
  static constexpr std::size_t Mask = Ring::Capacity - 1;
  // Interval k reads knots k - 2 .. k + 3 and rows k - 1 .. newest: it is evaluated at the
  // latest when that many knots follow it.
  static constexpr std::size_t Reach = Ring::Capacity - 8;

public:
  QuadraticStream(std::size_t joint, const double*)
    : Joint(joint)
  {
  }

  void Query() { this->Knots.MarkQuery(); }

  void Knot(const Recording& data, std::size_t pose)
  {
    this->Knots.Add(pose);
    const std::size_t count = this->Knots.Count();
    const KnotReader<Ring> knots{ data, this->Knots, this->Joint };
    // The sites and the knots between them, as the whole solve computes them.
    const double x = data.Times[pose];
    if (count == 1)
    {
      this->First = x;
    }
    else
    {
      this->Midpoints[(count - 2) & Mask] = (this->Sites[(count - 2) & Mask] + x) / 2.0;
    }
    this->Sites[(count - 1) & Mask] = x;
    // Row i spans knots up to max(i + 3, 4), each a midpoint once a knot follows it.
    while (count >= 5 && this->System.Count() + 4 <= count)
    {
      this->Eliminate(knots, this->System.Count(), Unbounded);
    }
    while (this->Next + 1 < count)
    {
      const std::size_t k = this->Next;
      if (this->Knots.HasQueries(k))
      {
        const bool ready = this->System.Count() >= k + 3;
        if (!ready || (count < k + Reach && !this->Settled(k)))
        {
          break;
        }
        this->Evaluate(knots, k, this->System.Count() - 1, Unbounded);
      }
      ++this->Next;
    }
  }

  void Finish(const Recording& data)
  {
    const std::size_t total = this->Knots.Count();
    const KnotReader<Ring> knots{ data, this->Knots, this->Joint };
    if (total >= 3)
    {
      while (this->System.Count() < total)
      {
        this->Eliminate(knots, this->System.Count(), total);
      }
    }
    for (; this->Next + 1 < total; ++this->Next)
    {
      if (!this->Knots.HasQueries(this->Next))
      {
        continue;
      }
      if (total >= 3)
      {
        this->Evaluate(knots, this->Next, total - 1, total);
      }
      else
      {
        knots.Line(this->Next); // two knots: the straight line, as InterpolateQuadratic()
      }
    }
  }

private:
  // Knot j of the B-splines of n sites (Unbounded while the pass goes on): the first site
  // three times, the midpoints, the last site three times (QuadraticKnot()).
  double KnotAt(std::size_t j, std::size_t n) const
  {
    if (j <= 2)
    {
      return this->First;
    }
    if (j >= n)
    {
      return this->Sites[(n - 1) & Mask];
    }
    return this->Midpoints[(j - 2) & Mask];
  }

  void Basis(std::size_t j, std::size_t n, double v, double b[3]) const
  {
    const double t[4] = { this->KnotAt(j - 1, n), this->KnotAt(j, n), this->KnotAt(j + 1, n),
      this->KnotAt(j + 2, n) };
    QuadraticBasisOf(t, v, b);
  }

  // Row i of the system of n sites, eliminated.
  void Eliminate(const KnotReader<Ring>& knots, std::size_t i, std::size_t n)
  {
    const std::size_t j = QuadraticSiteSpan(i, n);
    double b[3];
    this->Basis(j, n, this->Sites[i & Mask], b);
    const QuadraticRow row = QuadraticRowOf(i, j, b);
    const double right[3] = { knots.Y(i, 0), knots.Y(i, 1), knots.Y(i, 2) };
    this->System.Eliminate(i, row.Sub, row.Diagonal, row.Super, right);
  }

  double Ratio(std::size_t row) const { return this->System.Ratio(row); }

  // Whether the rows eliminated so far decide the coefficients of interval k (rows k - 1 ..
  // k + 2) to within 2^-60 of the next row's.
  bool Settled(std::size_t k)
  {
    static const double Negligible = std::ldexp(1.0, -60);
    const std::size_t newest = this->System.Count() - 1;
    if (this->ProductOf != k)
    {
      // The rows of the interval's own coefficients may carry an error on to the lower ones.
      this->ProductOf = k;
      this->Product = 1.0;
      for (std::size_t r = k == 0 ? 0 : k - 1; r < k + 2; ++r)
      {
        this->Product *= std::fmax(1.0, this->Ratio(r));
      }
      this->ProductTo = k + 1;
    }
    for (; this->ProductTo < newest; ++this->ProductTo)
    {
      this->Product *= this->Ratio(this->ProductTo + 1);
    }
    return this->Product <= Negligible;
  }

  // Interval k's samples from the back-substitution started at row `from` (the unknown
  // after it taken as 0 unless `from` is the last row, whose Super is 0).
  void Evaluate(const KnotReader<Ring>& knots, std::size_t k, std::size_t from, std::size_t n) const
  {
    const std::size_t lo = k == 0 ? 0 : k - 1;
    const std::size_t hi = std::min(k + 2, from);
    double c[4][3]; // the coefficients of rows lo .. hi
    this->System.Solve(from, lo, hi, c);
    const auto knot = [this, n](std::size_t j) { return this->KnotAt(j, n); };
    const Recording& data = knots.Data;
    const std::size_t left = this->Knots.Pose(k);
    const std::size_t right = this->Knots.Pose(k + 1);
    for (std::size_t q = left + 1; q < right; ++q)
    {
      if (!IsInterpolated(data.Labels[q * data.Joints + this->Joint]))
      {
        continue;
      }
      const double v = data.Times[q];
      const std::size_t j = QuadraticQuerySpan(knot, k, n, v);
      double b[3];
      this->Basis(j, n, v, b);
      double* target = data.At(q, this->Joint);
      for (int a = 0; a < 3; ++a)
      {
        const double value = QuadraticValue(c[j - 2 - lo][a], c[j - 1 - lo][a], c[j - lo][a], b);
        if (std::isfinite(value))
        {
          target[a] = value;
        }
      }
    }
  }

  std::size_t Joint;
  Ring Knots;
  std::size_t Next = 0; // the first interval not evaluated yet
  double First = 0.0;   // the first site
  double Sites[Ring::Capacity];
  double Midpoints[Ring::Capacity]; // of sites k and k + 1, at k
  EliminatedRows<Ring::Capacity> System;
  // The bound on what the rows after ProductTo can change in interval ProductOf.
  std::size_t ProductOf = Unbounded;
  std::size_t ProductTo = 0;
  double Product = 1.0;
};

// Visits the listed joints of every pose together, in memory order.
template<typename Stream>
void Pass(const Recording& data, std::size_t poses, const std::uint8_t* missing,
  const std::vector<std::size_t>& listed, std::vector<Stream>& streams)
{
  // The pass reads labels and flags; the positions of the few knots around an artifact are
  // read only when it is evaluated, a few poses later, and would each come from memory.
  // Asking for the listed joints' part of a pose a few poses ahead has them in cache.
  constexpr std::size_t Ahead = 8;
  constexpr std::size_t Line = 64;
  const std::size_t span = (listed.back() - listed.front() + 1) * 3 * sizeof(double);
  for (std::size_t p = 0; p < poses; ++p)
  {
    if (p + Ahead < poses)
    {
      const char* first = reinterpret_cast<const char*>(data.At(p + Ahead, listed.front()));
      for (std::size_t offset = 0; offset < span; offset += Line)
      {
        __builtin_prefetch(first + offset);
      }
    }
    const std::size_t row = p * data.Joints;
    for (std::size_t g = 0; g < listed.size(); ++g)
    {
      const std::size_t i = row + listed[g];
      if (IsInterpolated(data.Labels[i]))
      {
        streams[g].Query();
      }
      else if (!missing[i])
      {
        streams[g].Knot(data, p);
      }
    }
  }
  for (auto& stream : streams)
  {
    stream.Finish(data);
  }
}

template<typename Stream>
void Run(const Recording& data, std::size_t poses, const std::uint8_t* missing,
  const std::vector<std::size_t>& listed, const std::vector<double>& largest)
{
  std::vector<Stream> streams;
  streams.reserve(listed.size());
  for (std::size_t g = 0; g < listed.size(); ++g)
  {
    streams.emplace_back(listed[g], largest.empty() ? nullptr : largest.data() + 3 * g);
  }
  Pass(data, poses, missing, listed, streams);
}

} // namespace

void Reinterpolate(Interpolant kind, const double* times, std::size_t poses, std::size_t joints,
  PositionRows positions, const std::uint8_t* labels, const std::uint8_t* missing,
  const std::vector<std::size_t>& listed)
{
  if (listed.empty())
  {
    return;
  }
  const Recording data{ times, joints, positions, labels };
  switch (kind)
  {
    case Interpolant::Linear:
      Run<LocalStream<Interpolant::Linear>>(data, poses, missing, listed, {});
      break;
    case Interpolant::Pchip:
      Run<LocalStream<Interpolant::Pchip>>(data, poses, missing, listed, {});
      break;
    case Interpolant::CubicNotAKnot:
      Run<SplineStream>(data, poses, missing, listed, {});
      break;
    case Interpolant::Nearest:
      Run<LocalStream<Interpolant::Nearest>>(data, poses, missing, listed, {});
      break;
    case Interpolant::NearestUp:
      Run<LocalStream<Interpolant::NearestUp>>(data, poses, missing, listed, {});
      break;
    case Interpolant::Previous:
      Run<LocalStream<Interpolant::Previous>>(data, poses, missing, listed, {});
      break;
    case Interpolant::Next:
      Run<LocalStream<Interpolant::Next>>(data, poses, missing, listed, {});
      break;
    case Interpolant::Zero:
      Run<LocalStream<Interpolant::Zero>>(data, poses, missing, listed, {});
      break;
    case Interpolant::SLinear:
      Run<LocalStream<Interpolant::SLinear>>(data, poses, missing, listed, {});
      break;
    case Interpolant::Quadratic:
      Run<QuadraticStream>(data, poses, missing, listed, {});
      break;
    case Interpolant::Akima:
    {
      std::vector<AkimaLargestStream> weights;
      weights.reserve(listed.size());
      for (const std::size_t joint : listed)
      {
        weights.emplace_back(joint);
      }
      Pass(data, poses, missing, listed, weights);
      std::vector<double> largest;
      for (const auto& stream : weights)
      {
        largest.insert(largest.end(), stream.Largest(), stream.Largest() + 3);
      }
      Run<LocalStream<Interpolant::Akima>>(data, poses, missing, listed, largest);
      break;
    }
  }
}

} // namespace jitter
