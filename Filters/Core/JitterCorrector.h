// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterCorrector_h
#define JitterCorrector_h

#include "JitterTypes.h"

#include <string>
#include <vector>

namespace jitter
{

// Empty when the parameters are usable, otherwise the reason, naming the parameter.
std::string ValidateParameters(const Parameters& parameters);

// Empty when the timestamps are finite and strictly increasing, otherwise the reason,
// naming the first offending pose.
std::string ValidateTimes(const double* times, std::size_t poses);

// Runs detection and correction over the whole recording, as the specification defines,
// into a new Result. Throws jitter::Error when the parameters or the timestamps are invalid.
Result Correct(const RecordingView& recording, const Parameters& parameters);

// One detected event of one joint: the poses it covers (those corrected, held or left),
// and the fastest movement of the input across it.
struct Event
{
  std::size_t Joint = 0;
  Label Type = Label::None; // Twitch, Jump, Held or Detected
  std::size_t FirstPose = 0;
  std::size_t LastPose = 0;
  double PeakSpeed = 0.0; // m/s
};

// The original value of a sample the correction changed, so that the input can be had
// back without keeping a second copy of the recording.
struct UndoEntry
{
  std::size_t Sample; // pose * joints + joint
  double Original[3];
};

// The originals of every changed sample, in fixed-size blocks: it grows without ever
// moving what it holds (a long dirty recording changes millions of samples).
class UndoLog
{
public:
  void Add(std::size_t sample, const double* original);
  // Moves the other log's blocks into this one.
  void Take(UndoLog& other);
  // Puts the originals back: the positions become the input again. Then empties the log,
  // keeping its memory for the next correction (a property change corrects again).
  void Restore(double* positions);
  std::size_t Size() const;

private:
  static constexpr std::size_t BlockEntries = 1 << 14;
  std::vector<std::vector<UndoEntry>> Blocks;
  std::size_t Used = 0; // blocks in use; the others are empty and kept for reuse
};

// The correction where the data is: positions are corrected in place, joint by joint.
// Joints are independent, so disjoint joint ranges may run on different threads at once,
// with the same result as one run over all joints.
class InPlaceCorrection
{
public:
  // Validates (throws jitter::Error) and computes the window of every pose once.
  InPlaceCorrection(
    const double* times, std::size_t poses, std::size_t joints, const Parameters& parameters);

  // Corrects joints [begin, end) of `positions` (pose-major, 3 per joint); fills their
  // `labels` and `missing` flags (one per sample, pose-major); adds the original of every
  // changed sample to `undo`, and every event to `events`, when they are given (events in
  // pose order for each joint).
  Counts Run(double* positions, std::uint8_t* labels, std::uint8_t* missing, std::size_t begin,
    std::size_t end, UndoLog* undo, std::vector<Event>* events = nullptr) const;

  std::size_t Poses() const { return this->PoseCount; }
  std::size_t Joints() const { return this->JointCount; }

private:
  const double* Times;
  std::size_t PoseCount;
  std::size_t JointCount;
  Parameters Params;
  std::vector<std::size_t> Windows;
};

// Speeds of every joint at one pose, in m/s, along the corrected trajectory: 0 at the
// first pose and where the previous sample is missing, NaN where the sample is missing.
void ComputeSpeeds(const double* times, std::size_t joints, const double* positions,
  const std::uint8_t* missing, double metresPerUnit, std::size_t pose, double* speeds);

} // namespace jitter

#endif
