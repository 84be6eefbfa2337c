// SPDX-License-Identifier: BSD-3-Clause
#include "InPlaceCorrection.h"

#include "EffectiveWindow.h"
#include "HugePages.h"
#include "JitterError.h"
#include "Labels.h"
#include "Methods.h"
#include "ParameterChecks.h"
#include "Reinterpolation.h"
#include "Speeds.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace jitter
{
namespace
{

constexpr std::uint8_t None = static_cast<std::uint8_t>(Label::None);
constexpr std::uint8_t TwitchLabel = static_cast<std::uint8_t>(Label::Twitch);
constexpr std::uint8_t JumpLabel = static_cast<std::uint8_t>(Label::Jump);
constexpr std::uint8_t HeldLabel = static_cast<std::uint8_t>(Label::Held);
constexpr std::uint8_t DetectedLabel = static_cast<std::uint8_t>(Label::Detected);

// The squared distance of a step into pose p below which its speed is certainly below a
// threshold T, divided by T^2. Most steps are far slower than the threshold. A squared
// distance below (T * dt / scale)^2, less a margin of 1e-12 (a thousand times the rounding
// of either side), is certainly below the threshold once rounded as the speed is, so the
// square root and the division are only computed near or above it: the same decisions to
// the bit, without their latency at every sample.
double PerSquaredThreshold(const double* times, std::size_t p, double scale)
{
  const double dt = times[p] - times[p - 1];
  return (dt / scale) * (dt / scale) * (1.0 - 1e-12);
}

// The first joint of [j, end) whose step into this pose may exceed its threshold: not
// corrected already, neither sample missing, and a squared distance not certainly below
// the joint's limit (PerSquaredThreshold). A small loop of its own, so that the few values
// it needs stay in registers: nearly every sample ends here.
template<bool PerJointSettings>
std::size_t NextCandidate(const double* previous, const double* current, const std::uint8_t* labels,
  const std::uint8_t* missing, const std::uint8_t* missingBefore, std::size_t j, std::size_t end,
  double globalLimit, const double* squaredThresholds, double perSquaredThreshold)
{
  for (; j < end; ++j)
  {
    if (IsInterpolated(labels[j]))
    {
      continue; // corrected once: never detected or corrected again
    }
    if (missing[j] | missingBefore[j])
    {
      continue; // nothing is detected against, or across, a missing sample
    }
    double limit = globalLimit;
    if constexpr (PerJointSettings)
    {
      limit = squaredThresholds[j] * perSquaredThreshold;
    }
    if (!(SquaredDistance(previous + 3 * j, current + 3 * j) < limit))
    {
      return j;
    }
  }
  return end;
}

// The first j of [j, end) where `a` or `b` has a nonzero byte, eight bytes at a time.
std::size_t FirstSet(const std::uint8_t* a, const std::uint8_t* b, std::size_t j, std::size_t end)
{
  for (; j + 8 <= end; j += 8)
  {
    std::uint64_t left = 0;
    std::uint64_t right = 0;
    std::memcpy(&left, a + j, 8);
    std::memcpy(&right, b + j, 8);
    if (left | right)
    {
      break;
    }
  }
  for (; j < end; ++j)
  {
    if (a[j] | b[j])
    {
      return j;
    }
  }
  return end;
}

// Where a block of joints writes its labels while it runs: the caller's (a row of every
// joint a pose), or a buffer of the block's own, copied into the caller's when the block
// ends, however it ends: a block narrower than the recording has its own, since blocks
// run at once on different threads each write a part of every pose's labels, 64 joints
// being one cache line a pose: written there, each store takes the line from the other
// core (the blocks of a 100,000-pose, 64-joint recording took 37 ms instead of 33 on two
// threads). The block's own rows are its joints only.
class BlockLabels
{
public:
  BlockLabels(
    std::uint8_t* shared, std::size_t poses, std::size_t joints, std::size_t begin, std::size_t end)
    : Shared(shared)
    , Poses(poses)
    , Joints(joints)
    , Begin(begin)
    , Width(end - begin)
  {
    if (this->Width == 0 || this->Width == joints)
    {
      return;
    }
    // Row p at p * Width, indexed by joint: the rows begin `begin` bytes into the buffer.
    this->Own = PageBuffer(begin + poses * this->Width);
    std::memset(this->OwnRows() + begin, None, poses * this->Width);
  }

  ~BlockLabels() { this->CopyBack(); }
  BlockLabels(const BlockLabels&) = delete;
  BlockLabels& operator=(const BlockLabels&) = delete;

  // The label of sample (p, j) of the block is at Rows()[p * Stride() + j].
  std::uint8_t* Rows() const { return this->Own.data() ? this->OwnRows() : this->Shared; }
  std::size_t Stride() const { return this->Own.data() ? this->Width : this->Joints; }
  std::uint8_t* SharedRows() const { return this->Shared; }

  // The block's labels into the caller's, once.
  void CopyBack() noexcept
  {
    if (!this->Own.data() || this->CopiedBack)
    {
      return;
    }
    for (std::size_t p = 0; p < this->Poses; ++p)
    {
      std::memcpy(this->Shared + p * this->Joints + this->Begin,
        this->OwnRows() + this->Begin + p * this->Width, this->Width);
    }
    this->CopiedBack = true;
  }

private:
  std::uint8_t* OwnRows() const { return reinterpret_cast<std::uint8_t*>(this->Own.data()); }

  std::uint8_t* Shared;
  std::size_t Poses;
  std::size_t Joints;
  std::size_t Begin;
  std::size_t Width;
  PageBuffer Own;
  bool CopiedBack = false;
};

// One run over a range of joints. Positions are corrected in place: the detection only
// ever reads input samples that no correction has reached yet (the scan and the end
// anchor lie after everything written so far), except for a hold, which needs the
// original previous sample; each joint keeps the original of its last changed sample
// for that.
class JointRangeCorrector
{
public:
  // Per joint, when given (else every joint has the parameters' own): its threshold (an
  // infinite one for a joint left out: no speed exceeds it, so the joint stays as it is,
  // unlabelled) and its window per pose.
  struct PerJoint
  {
    const double* Thresholds = nullptr;
    const double* SquaredThresholds = nullptr; // for the squared-distance test
    const std::size_t* const* Windows = nullptr;
  };

  JointRangeCorrector(const double* times, std::size_t poses, std::size_t joints,
    const Parameters& parameters, const std::vector<std::size_t>& windows, PerJoint perJoint,
    PositionRows positions, BlockLabels& labels, std::uint8_t* missing, UndoLog* undo,
    std::vector<Event>* events)
    : Times(times)
    , Poses(poses)
    , Joints(joints)
    , Params(parameters)
    , Windows(windows)
    , Joint(perJoint)
    , Positions(positions.Data)
    , PositionStride(positions.Stride)
    , Block(labels)
    , Labels(labels.Rows())
    , LabelStride(labels.Stride())
    , Missing(missing)
    , Log(undo)
    , Events(events)
  {
  }

  // Told how far the block is, every few thousand poses; its Stopped goes through.
  void SetProgress(const Progress* progress) { this->Reports = progress; }

  // Prepare's marks for every pose, the labels and missing flags it wrote beside them.
  void SetCandidates(const std::uint8_t* candidates) { this->Candidates = candidates; }

  Counts Correct(std::size_t begin, std::size_t end)
  {
    // The loop is made four times: the recording's parameters for every joint (the
    // reference's own case, kept as tight as it was), or each joint's; every sample tested,
    // or only Prepare's candidates.
    if (this->Candidates)
    {
      return this->Joint.Thresholds ? this->CorrectRange<true, true>(begin, end)
                                    : this->CorrectRange<false, true>(begin, end);
    }
    return this->Joint.Thresholds ? this->CorrectRange<true, false>(begin, end)
                                  : this->CorrectRange<false, false>(begin, end);
  }

private:
  template<bool PerJointSettings, bool Screened>
  Counts CorrectRange(std::size_t begin, std::size_t end)
  {
    Counts totals;
    if constexpr (!Screened)
    {
      this->FindMissing(begin, end);
      for (std::size_t p = 0; p < this->Poses; ++p)
      {
        std::fill(this->LabelRow(p) + begin, this->LabelRow(p) + end, None);
      }
    }
    if (this->Poses < 2 || begin >= end)
    {
      return totals;
    }
    this->LastChanged.assign((end - begin) * 3, 0.0);
    this->HasCorrections.assign(end - begin, 0);
    this->Begin = begin;
    const double scale = this->Params.MetresPerUnit;
    const double globalThreshold = this->Params.VelocityThreshold;
    const std::size_t poses = this->Poses;
    const std::size_t joints = this->Joints;

    // Visiting every joint of the range at pose p before pose p + 1 reads the data in
    // memory order and gives the same result as one joint at a time.
    // Locals, not members: the stores into the labels (bytes, which may alias anything)
    // would otherwise have every member read again at every sample.
    std::uint8_t* const labels = this->Labels;
    const std::size_t labelStride = this->LabelStride;
    const double* const thresholds = this->Joint.Thresholds;
    const double* const squaredThresholds = this->Joint.SquaredThresholds;
    const std::size_t* const* const jointWindows = this->Joint.Windows;
    // The last pose never starts an artifact: nothing happens there.
    // With a re-interpolation to follow, the detection is reported as half the block.
    const double reported =
      FindMethod(this->Params.InterpolationMethod)->Reinterpolates ? 0.5 : 1.0;
    std::size_t lastMarked = 0; // the last pose with a candidate in the block, plus one
    for (std::size_t p = 1; p + 1 < poses; ++p)
    {
      if (this->Reports && p % 4096 == 0)
      {
        this->Reports->Report(static_cast<double>(begin) + static_cast<double>(end - begin) *
                                                             reported * static_cast<double>(p) /
                                                             static_cast<double>(poses),
          static_cast<double>(joints));
      }
      const double dt = this->Times[p] - this->Times[p - 1];
      const std::size_t window = this->Windows[p];
      const double perSquaredThreshold = PerSquaredThreshold(this->Times, p, scale);
      const double globalLimit = globalThreshold * globalThreshold * perSquaredThreshold;
      const std::size_t row = p * joints;
      std::uint8_t* const labelRow = labels + p * labelStride;
      if constexpr (Screened)
      {
        this->PrefetchAhead(p, begin, end, lastMarked);
      }
      for (std::size_t j = begin;; ++j)
      {
        std::size_t last = end;
        if constexpr (Screened)
        {
          // A candidate in the input, or a sample whose previous one has a label (a changed
          // one may have moved it since). Every other sample would be passed over by
          // NextCandidate: its step is that of the input, certainly below its limit, or it
          // has a missing side.
          j = FirstSet(this->Candidates + row, labelRow - labelStride, j, end);
          last = std::min(j + 1, end); // that sample alone is tested below
        }
        const std::size_t found = NextCandidate<PerJointSettings>(this->At(p - 1, 0),
          this->At(p, 0), labelRow, this->Missing + row, this->Missing + row - joints, j, last,
          globalLimit, squaredThresholds, perSquaredThreshold);
        if (Screened && found == last && last < end)
        {
          continue; // not a candidate after all
        }
        j = found;
        if (j >= end)
        {
          break;
        }
        const double threshold = PerJointSettings ? thresholds[j] : globalThreshold;
        const double* reference = this->At(p - 1, j);
        const double speed = scale * Distance(reference, this->At(p, j)) / dt;
        if (!(speed > threshold))
        {
          continue; // the sample stays as it is
        }
        // The window only once an artifact starts: rare, and a load per sample otherwise.
        std::size_t w = window;
        if constexpr (PerJointSettings)
        {
          w = jointWindows[j][p];
        }
        if (w < 2)
        {
          // Too short a window to interpolate: hold the ORIGINAL previous position.
          double original[3];
          this->OriginalAt(p - 1, j, original);
          this->Record(j, Label::Held, p, p, speed);
          this->Change(p, j, original, HeldLabel);
          continue;
        }
        const std::size_t scanEnd = std::min(p + w, poses) - 1;
        for (std::size_t k = p + 1; k <= scanEnd; ++k)
        {
          if (this->Missing[k * joints + j])
          {
            // A gap cuts the window: the artifact cannot be bounded, so it is left.
            labelRow[j] = DetectedLabel;
            this->Record(j, Label::Detected, p, k - 1, this->PeakSpeed(p, j, k - 1, speed));
            break;
          }
          // Divided by the single step dt, not by t[k] - t[p-1], as the reference does.
          const double back = scale * Distance(reference, this->At(k, j)) / dt;
          if (back < threshold)
          {
            this->Resolve(
              p, j, k, TwitchLabel, this->Params.CorrectTwitches, totals.Twitches, totals);
            break;
          }
          if (k == p + w - 1 || k == poses - 1)
          {
            this->Resolve(p, j, k, JumpLabel, this->Params.CorrectJumps, totals.Jumps, totals);
            break;
          }
        }
      }
    }
    if (FindMethod(this->Params.InterpolationMethod)->Reinterpolates)
    {
      this->Block.CopyBack(); // read by the re-interpolation where they are shared
      this->Reinterpolate(begin, end);
    }
    return totals;
  }

  // Only the candidates are tested, but an artifact reads its joint's positions at the
  // poses that follow (its window, its peak speed, the anchor), and a dirty recording has
  // one nearly everywhere: without the block's positions read pose after pose, each of
  // those would wait for memory. So while candidates are near, the block's part of the
  // pose a few poses ahead is asked for; a clean stretch is not read at all.
  static constexpr std::size_t PrefetchDistance = 8;
  static constexpr std::size_t PrefetchSpan = 16; // poses after a candidate

  void PrefetchAhead(
    std::size_t p, std::size_t begin, std::size_t end, std::size_t& lastMarked) const
  {
    const std::size_t ahead = p + PrefetchDistance;
    if (ahead >= this->Poses)
    {
      return;
    }
    const std::uint8_t* marks = this->Candidates + ahead * this->Joints;
    if (FirstSet(marks, marks, begin, end) < end)
    {
      lastMarked = ahead + 1;
    }
    if (lastMarked == 0 || ahead + 1 - lastMarked >= PrefetchSpan)
    {
      return;
    }
    const char* from = reinterpret_cast<const char*>(this->At(ahead, begin));
    const char* to = reinterpret_cast<const char*>(this->At(ahead, end));
    for (; from < to; from += 64)
    {
      __builtin_prefetch(from);
    }
  }

  // The labels of pose p, indexed by joint (the block's joints only, when they are its own).
  std::uint8_t* LabelRow(std::size_t p) const { return this->Labels + p * this->LabelStride; }

  double* At(std::size_t p, std::size_t j) const
  {
    return this->Positions + (p * this->PositionStride + j) * 3;
  }

  // The input value of a sample, even if the correction has changed it already.
  void OriginalAt(std::size_t p, std::size_t j, double* out) const
  {
    const bool changed = IsChanged(this->LabelRow(p)[j]);
    const double* source =
      changed ? this->LastChanged.data() + (j - this->Begin) * 3 : this->At(p, j);
    std::copy_n(source, 3, out);
  }

  void Change(std::size_t p, std::size_t j, const double* value, std::uint8_t label)
  {
    double* target = this->At(p, j);
    double* original = this->LastChanged.data() + (j - this->Begin) * 3;
    std::copy_n(target, 3, original);
    if (this->Log)
    {
      this->Log->Add(p * this->Joints + j, target);
    }
    std::copy_n(value, 3, target);
    this->LabelRow(p)[j] = label;
  }

  // An artifact starting at pose p ends at pose b: interpolate it, or leave the event as
  // it is (labelled) when that kind of correction is off.
  void Resolve(std::size_t p, std::size_t j, std::size_t b, std::uint8_t kind, bool enabled,
    std::size_t& counter, Counts& totals)
  {
    const double peak = this->Events ? this->PeakSpeed(p, j, b, 0.0) : 0.0;
    if (!enabled)
    {
      this->LabelRow(p)[j] = DetectedLabel;
      this->Record(j, Label::Detected, p, b - 1, peak);
      return;
    }
    this->Record(j, static_cast<Label>(kind), p, b - 1, peak);
    // Anchors: the corrected pose a and the ORIGINAL pose b; b itself is not modified.
    const std::size_t a = p - 1;
    double start[3];
    double finish[3];
    std::copy_n(this->At(a, j), 3, start);
    std::copy_n(this->At(b, j), 3, finish);
    const double span = this->Times[b] - this->Times[a];
    for (std::size_t q = a + 1; q < b; ++q)
    {
      const double f = (this->Times[q] - this->Times[a]) / span;
      double value[3];
      for (int axis = 0; axis < 3; ++axis)
      {
        value[axis] = start[axis] - f * (start[axis] - finish[axis]);
      }
      this->Change(q, j, value, kind);
    }
    totals.CorrectedPoints += b - a - 1;
    this->HasCorrections[j - this->Begin] = 1;
    ++counter;
  }

  void Record(std::size_t j, Label type, std::size_t first, std::size_t last, double peak)
  {
    if (this->Events)
    {
      this->Events->push_back({ j, type, first, last, peak });
    }
  }

  // The fastest step of the input from the corrected pose p-1 through pose last + 1 (the
  // pose that ends the event), or `atLeast`. Only input samples are read: nothing after
  // p-1 has been changed yet.
  double PeakSpeed(std::size_t p, std::size_t j, std::size_t last, double atLeast) const
  {
    double peak = atLeast;
    const std::size_t end = std::min(last + 1, this->Poses - 1);
    for (std::size_t q = p; q <= end; ++q)
    {
      if (this->Missing[q * this->Joints + j])
      {
        break;
      }
      const double speed = this->Params.MetresPerUnit *
                           Distance(this->At(q - 1, j), this->At(q, j)) /
                           (this->Times[q] - this->Times[q - 1]);
      peak = speed > peak ? speed : peak; // std::fmax: speeds are never NaN, peak is not
    }
    return peak;
  }

  void FindMissing(std::size_t begin, std::size_t end)
  {
    for (std::size_t p = 0; p < this->Poses; ++p)
    {
      for (std::size_t j = begin; j < end; ++j)
      {
        this->Missing[p * this->Joints + j] =
          IsMissingSample(this->At(p, j), this->Params.TreatZerosAsMissing);
      }
    }
  }

  // Every twitch or jump sample of a joint is estimated again, per axis, from all the
  // joint's remaining samples (untouched, held, detected; never missing ones). Joints
  // without corrections are left out.
  void Reinterpolate(std::size_t begin, std::size_t end)
  {
    const Interpolant kind = FindMethod(this->Params.InterpolationMethod)->Kind;
    std::vector<std::size_t> corrected;
    for (std::size_t j = begin; j < end; ++j)
    {
      if (this->HasCorrections[j - begin])
      {
        corrected.push_back(j);
      }
    }
    jitter::Reinterpolate(kind, this->Times, this->Poses, this->Joints,
      PositionRows{ this->Positions, this->PositionStride }, this->Block.SharedRows(),
      this->Missing, corrected);
  }

  const double* Times;
  std::size_t Poses;
  std::size_t Joints;
  const Parameters& Params;
  const std::vector<std::size_t>& Windows;
  PerJoint Joint;
  double* Positions; // PositionRows: sample (p, j) at (p * PositionStride + j) * 3
  std::size_t PositionStride;
  BlockLabels& Block;
  std::uint8_t* Labels;
  std::size_t LabelStride;
  std::uint8_t* Missing;
  UndoLog* Log;
  std::vector<Event>* Events;
  const Progress* Reports = nullptr;
  const std::uint8_t* Candidates = nullptr;
  std::size_t Begin = 0;
  std::vector<double> LastChanged;          // per joint of the range: original of its last change
  std::vector<std::uint8_t> HasCorrections; // per joint of the range
};

} // namespace

InPlaceCorrection::InPlaceCorrection(const double* times, std::size_t poses, std::size_t joints,
  const Parameters& parameters, const std::vector<JointSetting>& settings)
  : Times(times)
  , PoseCount(poses)
  , JointCount(joints)
  , Params(parameters)
  , LayoutInUse(poses, joints)
{
  std::string why = ValidateParameters(parameters);
  if (why.empty())
  {
    why = ValidateTimes(times, poses);
  }
  if (!why.empty())
  {
    throw Error(why);
  }
  this->Windows = EffectiveWindows(times, poses, parameters.Window, parameters.Unit);
  if (settings.empty())
  {
    return;
  }
  if (settings.size() != joints)
  {
    throw Error("joint settings for " + std::to_string(settings.size()) +
                " joints, the recording has " + std::to_string(joints));
  }
  // Each distinct window's per-pose windows are computed once.
  std::vector<double> windows;
  std::vector<std::size_t> windowIndex(joints);
  this->Thresholds.resize(joints);
  this->SquaredThresholds.resize(joints);
  for (std::size_t j = 0; j < joints; ++j)
  {
    const JointSetting& setting = settings[j];
    Parameters own = parameters;
    own.VelocityThreshold = std::isnan(setting.VelocityThreshold) ? parameters.VelocityThreshold
                                                                  : setting.VelocityThreshold;
    own.Window = std::isnan(setting.Window) ? parameters.Window : setting.Window;
    why = ValidateParameters(own);
    if (!why.empty())
    {
      throw Error("joint " + std::to_string(j) + ": " + why);
    }
    this->Thresholds[j] =
      setting.Corrected ? own.VelocityThreshold : std::numeric_limits<double>::infinity();
    this->SquaredThresholds[j] = this->Thresholds[j] * this->Thresholds[j];
    const auto known = std::find(windows.begin(), windows.end(), own.Window);
    windowIndex[j] = static_cast<std::size_t>(known - windows.begin());
    if (known == windows.end())
    {
      windows.push_back(own.Window);
      this->WindowSets.push_back(own.Window == parameters.Window
                                   ? this->Windows
                                   : EffectiveWindows(times, poses, own.Window, parameters.Unit));
    }
  }
  this->WindowOf = std::move(windowIndex);
}

void InPlaceCorrection::SetLayout(PositionLayout layout)
{
  if (layout.Poses() != this->PoseCount || layout.Joints() != this->JointCount)
  {
    throw Error("positions laid out for " + std::to_string(layout.Poses()) + " poses x " +
                std::to_string(layout.Joints()) + " joints, the recording has " +
                std::to_string(this->PoseCount) + " x " + std::to_string(this->JointCount));
  }
  this->LayoutInUse = std::move(layout);
}

void InPlaceCorrection::Prepare(const double* positions, std::uint8_t* labels,
  std::uint8_t* missing, std::uint8_t* candidates, std::size_t first, std::size_t last) const
{
  last = std::min(last, this->PoseCount);
  if (first >= last)
  {
    return;
  }
  const std::size_t joints = this->JointCount;
  const bool zeros = this->Params.TreatZerosAsMissing;
  const double scale = this->Params.MetresPerUnit;
  const double globalThreshold = this->Params.VelocityThreshold;
  const bool perJoint = !this->SquaredThresholds.empty();
  const PositionLayout& layout = this->LayoutInUse;
  const std::vector<PositionRows> blocks = layout.EveryBlockRows(const_cast<double*>(positions));
  std::fill(labels + first * joints, labels + last * joints, None);
  std::fill(candidates + first * joints, candidates + last * joints, std::uint8_t{ 0 });
  // A block after the other: each thread then reads one stream of positions at a time.
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const std::size_t begin = layout.BlockBegin(b);
    const std::size_t end = layout.BlockEnd(b);
    for (std::size_t p = first; p < last; ++p)
    {
      const std::size_t row = p * joints;
      const double* current = blocks[b].At(p, 0);
      for (std::size_t j = begin; j < end; ++j)
      {
        missing[row + j] = IsMissingSample(current + 3 * j, zeros);
      }
      // As the scan tests them: poses 1 to the last but one.
      if (p == 0 || p + 1 >= this->PoseCount)
      {
        continue;
      }
      const double* previous = blocks[b].At(p - 1, 0);
      const double perSquaredThreshold = PerSquaredThreshold(this->Times, p, scale);
      const double globalLimit = globalThreshold * globalThreshold * perSquaredThreshold;
      // NextCandidate's test of every sample (no label yet), without a branch: a missing
      // side's distance is computed too, and masked. The first pose's previous flags are
      // another range's, perhaps not written yet: computed again.
      const bool firstRow = p == first;
      for (std::size_t j = begin; j < end; ++j)
      {
        const double limit =
          perJoint ? this->SquaredThresholds[j] * perSquaredThreshold : globalLimit;
        const bool below = SquaredDistance(previous + 3 * j, current + 3 * j) < limit;
        const bool missingBefore =
          firstRow ? IsMissingSample(previous + 3 * j, zeros) : missing[row - joints + j] != 0;
        candidates[row + j] = static_cast<std::uint8_t>(
          static_cast<unsigned>(!(missing[row + j] != 0 || missingBefore)) &
          static_cast<unsigned>(!below));
      }
    }
  }
}

Counts InPlaceCorrection::Run(double* positions, std::uint8_t* labels, std::uint8_t* missing,
  std::size_t begin, std::size_t end, UndoLog* undo, std::vector<Event>* events,
  const Progress* progress, const std::uint8_t* candidates) const
{
  end = std::min(end, this->JointCount);
  JointRangeCorrector::PerJoint perJoint;
  std::vector<const std::size_t*> windows;
  if (!this->Thresholds.empty())
  {
    for (const std::size_t w : this->WindowOf)
    {
      windows.push_back(this->WindowSets[w].data());
    }
    perJoint = { this->Thresholds.data(), this->SquaredThresholds.data(), windows.data() };
  }
  const PositionLayout& layout = this->LayoutInUse;
  auto correct = [&](std::size_t from, std::size_t to, std::vector<Event>* found)
  {
    BlockLabels blockLabels(labels, this->PoseCount, this->JointCount, from, std::max(from, to));
    JointRangeCorrector corrector(this->Times, this->PoseCount, this->JointCount, this->Params,
      this->Windows, perJoint,
      layout.Rows(positions, from < this->JointCount ? layout.BlockOf(from) : 0), blockLabels,
      missing, undo, found);
    corrector.SetProgress(progress);
    corrector.SetCandidates(candidates);
    return corrector.Correct(from, to);
  };
  if (begin >= end || layout.BlockOf(begin) == layout.BlockOf(end - 1))
  {
    return correct(begin, end, events);
  }
  Counts totals;
  std::vector<std::vector<Event>> pieces;
  for (std::size_t from = begin; from < end;)
  {
    const std::size_t to = std::min(end, layout.BlockEnd(layout.BlockOf(from)));
    pieces.emplace_back();
    totals += correct(from, to, events ? &pieces.back() : nullptr);
    from = to;
  }
  if (events)
  {
    std::vector<Event> merged;
    MergeEventRuns(pieces, merged);
    events->insert(events->end(), merged.begin(), merged.end());
  }
  return totals;
}

} // namespace jitter
