// SPDX-License-Identifier: BSD-3-Clause
// Plain data types of the jitter-correction core. Nothing here depends on VTK, so the
// algorithm can be tested, benchmarked and embedded without a pipeline.
#ifndef JitterTypes_h
#define JitterTypes_h

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace jitter
{

enum class WindowUnit
{
  Poses = 0,
  Seconds = 1,
  Milliseconds = 2
};

// How the samples of an artifact are estimated. Default is the straight line of the
// detection pass; the others re-estimate every corrected sample from all the joint's
// remaining samples afterwards. Names and interpolants of each: Methods.h.
enum class Method
{
  Default = 0,
  Linear = 1,
  Cubic = 2,
  Pchip = 3,
  Akima = 4,
  // SciPy's interp1d kinds, as the reference toolbox offers them ("interp1d_<kind>").
  Nearest = 5,
  NearestUp = 6,
  Previous = 7,
  Next = 8,
  Zero = 9,
  SLinear = 10,
  Quadratic = 11
};

// Values of the ArtifactType point array; they are part of the file and pipeline
// contract, so they are fixed numbers rather than an implementation detail. What each
// means and how it is named: Labels.h.
enum class Label : std::uint8_t
{
  None = 0,
  Twitch = 1,
  Jump = 2,
  Held = 3,
  Detected = 4
};

struct Parameters
{
  double VelocityThreshold = 1.0; // m/s, > 0
  double Window = 5.0;            // in WindowUnit; whole number when unit is Poses
  WindowUnit Unit = WindowUnit::Poses;
  Method InterpolationMethod = Method::Default;
  bool CorrectTwitches = true;
  bool CorrectJumps = true;
  double MetresPerUnit = 1.0; // scale of the position data: 1 m, 0.01 cm, 0.001 mm
  // (0, 0, 0) is a missing sample too (how some systems write an untracked marker). A
  // sample with any non-finite coordinate is always missing.
  bool TreatZerosAsMissing = false;
};

// What one joint is corrected with where it differs from the recording's Parameters: a
// joint left out passes through unchanged (label None, no events); a NaN threshold or
// window is the recording's own. The window is in the recording's WindowUnit.
struct JointSetting
{
  bool Corrected = true;
  double VelocityThreshold = std::numeric_limits<double>::quiet_NaN(); // m/s
  double Window = std::numeric_limits<double>::quiet_NaN();
};

// Read-only view of a recording. Positions are pose-major, the layout of one VTK points
// array per time step laid end to end: positions[(p * joints + j) * 3 + axis].
struct RecordingView
{
  const double* Times = nullptr;
  const double* Positions = nullptr;
  std::size_t Poses = 0;
  std::size_t Joints = 0;
};

struct Counts
{
  std::size_t Twitches = 0;
  std::size_t Jumps = 0;
  std::size_t CorrectedPoints = 0;

  Counts& operator+=(const Counts& other)
  {
    this->Twitches += other.Twitches;
    this->Jumps += other.Jumps;
    this->CorrectedPoints += other.CorrectedPoints;
    return *this;
  }
};

struct Result
{
  std::vector<double> Positions;     // same layout as RecordingView::Positions
  std::vector<std::uint8_t> Labels;  // one Label per (pose, joint), pose-major
  std::vector<double> Speeds;        // m/s along the corrected trajectory, 0 at pose 0
  std::vector<std::uint8_t> Missing; // 1 where the input sample is missing, pose-major
  Counts Totals;
};

} // namespace jitter

#endif
