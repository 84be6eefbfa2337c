// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterInPlaceCorrection_h
#define JitterInPlaceCorrection_h

#include "Events.h"
#include "JitterTypes.h"
#include "PositionLayout.h"
#include "Progress.h"
#include "UndoLog.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace jitter
{

// The correction where the data is: positions are corrected in place, joint by joint.
// Joints are independent, so disjoint joint ranges may run on different threads at once,
// with the same result as one run over all joints.
class InPlaceCorrection
{
public:
  // Validates (throws jitter::Error) and computes the window of every pose once. With
  // `settings` (one per joint, or none), each joint is corrected with its own threshold
  // and window, or left out; without, every joint with `parameters`, as the reference does.
  InPlaceCorrection(const double* times, std::size_t poses, std::size_t joints,
    const Parameters& parameters, const std::vector<JointSetting>& settings = {});

  // The layout of the positions given to Run and Prepare (pose-major unless told): the
  // same poses and joints as the correction's.
  void SetLayout(PositionLayout layout);

  // Corrects joints [begin, end) of `positions` (3 per joint, laid out as SetLayout() said); fills
  // their `labels` and `missing` flags (one per sample, pose-major); adds the original of every
  // changed sample to `undo`, and every event to `events`, when they are given (events in
  // pose order for each joint). `progress`, when given, is told how far the block is (in
  // joints of the recording: joints before the block, and the part of the block done), and
  // may stop it (Stopped, Progress.h): the block is then left part corrected, its changes
  // in `undo` (or known by their labels) to be put back.
  //
  // With `candidates` (from Prepare over every pose, with the labels and missing flags it
  // wrote), only the samples Prepare marked, and those after a changed sample, are tested
  // again: the same result, without reading every sample's position once more. Without,
  // the block is prepared by Run itself.
  // A range over several blocks of the layout is corrected a block after the other, its
  // events merged in pose then joint order.
  Counts Run(double* positions, std::uint8_t* labels, std::uint8_t* missing, std::size_t begin,
    std::size_t end, UndoLog* undo, std::vector<Event>* events = nullptr,
    const Progress* progress = nullptr, const std::uint8_t* candidates = nullptr) const;

  // Prepares poses [first, last) of every joint for Run: their missing flags, their labels
  // cleared, and a mark (1 in `candidates`, one byte per sample, pose-major) on each sample
  // whose step from the previous pose may exceed its joint's threshold. It reads only the
  // input, pose by pose: disjoint ranges of poses may be prepared at once on different
  // threads, each thread reading a contiguous part of the positions, where Run's blocks of
  // joints each read a part of every pose.
  void Prepare(const double* positions, std::uint8_t* labels, std::uint8_t* missing,
    std::uint8_t* candidates, std::size_t first, std::size_t last) const;

  std::size_t Poses() const { return this->PoseCount; }
  std::size_t Joints() const { return this->JointCount; }

private:
  const double* Times;
  std::size_t PoseCount;
  std::size_t JointCount;
  Parameters Params;
  PositionLayout LayoutInUse; // of the positions given to Run and Prepare
  std::vector<std::size_t> Windows;
  // With per-joint settings: each joint's threshold (infinite for a joint left out), and
  // which of the distinct windows it has (WindowSets[WindowOf[j]], one per pose). Empty
  // without.
  std::vector<double> Thresholds;
  std::vector<double> SquaredThresholds;
  std::vector<std::vector<std::size_t>> WindowSets;
  std::vector<std::size_t> WindowOf;
};

} // namespace jitter

#endif
