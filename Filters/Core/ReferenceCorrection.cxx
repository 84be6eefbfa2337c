// SPDX-License-Identifier: BSD-3-Clause
#include "ReferenceCorrection.h"

#include "InPlaceCorrection.h"
#include "Speeds.h"

namespace jitter
{

Result Correct(const RecordingView& recording, const Parameters& parameters,
  const std::vector<JointSetting>& settings)
{
  const InPlaceCorrection correction(
    recording.Times, recording.Poses, recording.Joints, parameters, settings);
  Result result;
  const std::size_t samples = recording.Poses * recording.Joints;
  result.Positions.assign(recording.Positions, recording.Positions + samples * 3);
  result.Labels.assign(samples, 0);
  result.Missing.assign(samples, 0);
  result.Totals = correction.Run(result.Positions.data(), result.Labels.data(),
    result.Missing.data(), 0, recording.Joints, nullptr);
  result.Speeds.resize(samples);
  for (std::size_t p = 0; p < recording.Poses; ++p)
  {
    ComputeSpeeds(recording.Times, recording.Joints, result.Positions.data(), result.Missing.data(),
      parameters.MetresPerUnit, p, result.Speeds.data() + p * recording.Joints);
  }
  return result;
}

} // namespace jitter
