// SPDX-License-Identifier: BSD-3-Clause
// C3D files made for the tests from a recipe, by code of their own (not the formats
// library's): each processor type, integer or float storage, analog samples, long labels
// lists, long recordings, a frame range in the TRIAL group, content after the frames.
#ifndef C3dRecipe_h
#define C3dRecipe_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace jitter_testing
{

struct C3dSample
{
  double X = 0.0;
  double Y = 0.0;
  double Z = 0.0;
  double Residual = 1.0; // the residual word: negative for an invalid sample
};

struct C3dRecipe
{
  int Processor = 1; // 1 Intel, 2 DEC, 3 MIPS
  bool FloatStorage = true;
  double Scale = 0.1; // |POINT:SCALE|: the step of integer storage
  double Rate = 100.0;
  std::uint32_t FirstFrame = 1;
  std::size_t Frames = 10;
  std::vector<std::string> Labels; // 255 per parameter: LABELS, LABELS2, ...
  std::size_t Points = 0;          // POINT:USED; 0 for as many as the labels
  std::string Units = "mm";        // no POINT:UNITS when empty
  std::size_t AnalogChannels = 0;
  std::size_t AnalogSamplesPerFrame = 1;
  // The frame range in TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD, POINT:FRAMES a real
  // (as files of more than 65535 frames have them); else POINT:FRAMES a 16-bit count.
  bool TrialFrames = false;
  bool GroupsAfterParameters = false; // the records in an unusual order
  std::string Trailer;                // bytes after the last frame
  std::function<C3dSample(std::size_t frame, std::size_t point)> Sample;
  std::function<double(std::size_t frame, std::size_t value)> Analog;
};

// The bytes of the file.
std::string MakeC3d(const C3dRecipe& recipe);

// The coordinate a file made from `recipe` holds for `value`: the 32-bit real it rounds
// to, or its nearest integer step.
double StoredCoordinate(const C3dRecipe& recipe, double value);

// Where the frames start in a file made from `recipe`, and the bytes of each.
std::size_t C3dDataOffset(const C3dRecipe& recipe);
std::size_t C3dFrameBytes(const C3dRecipe& recipe);

} // namespace jitter_testing

#endif
