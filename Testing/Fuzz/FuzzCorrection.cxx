// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the correction itself: the bytes choose the parameters, the
// timestamps and the positions (NaN and zeros included). Invalid parameters must be
// refused with jitter::Error; valid ones must give a result that keeps the invariants.
#include "JitterError.h"
#include "ReferenceCorrection.h"

#include "FuzzBytes.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{

using jitter_fuzz::Bytes;

void Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  }
}

bool Same(const double* a, const double* b)
{
  return std::memcmp(a, b, 3 * sizeof(double)) == 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Bytes bytes(data, size);
  jitter::Parameters parameters;
  const std::uint8_t flags = bytes.Byte();
  // Mostly sensible parameters, sometimes raw doubles to reach the validation.
  parameters.VelocityThreshold = (flags & 1) ? bytes.Double() : 0.05 + bytes.Byte() / 16.0;
  parameters.Unit = static_cast<jitter::WindowUnit>(bytes.Byte() % 3);
  parameters.Window = (flags & 2)                                    ? bytes.Double()
                      : parameters.Unit == jitter::WindowUnit::Poses ? bytes.Byte() % 12
                                                                     : bytes.Byte() / 32.0;
  parameters.InterpolationMethod = static_cast<jitter::Method>(bytes.Byte() % 12);
  parameters.CorrectTwitches = (flags & 4) == 0;
  parameters.CorrectJumps = (flags & 8) == 0;
  parameters.TreatZerosAsMissing = (flags & 16) != 0;
  parameters.MetresPerUnit = (flags & 32) ? 0.001 : 1.0;
  const std::size_t joints = 1 + bytes.Byte() % 4;

  std::vector<double> times;
  std::vector<double> positions;
  double t = 0.0;
  while (!bytes.Empty() && times.size() < 400)
  {
    const std::uint8_t step = bytes.Byte();
    t += (flags & 64) ? bytes.Double() : 0.01 + step / 256.0; // raw steps may go backwards
    times.push_back(t);
    for (std::size_t i = 0; i < joints * 3; ++i)
    {
      const std::uint8_t kind = bytes.Byte();
      positions.push_back(kind == 255 ? NAN : kind == 254 ? 0.0 : (kind - 127) / 64.0);
    }
  }

  jitter::Result result;
  try
  {
    result = jitter::Correct({ times.data(), positions.data(), times.size(), joints }, parameters);
  }
  catch (const jitter::Error&)
  {
    return 0;
  }
  const std::size_t samples = times.size() * joints;
  Check(result.Positions.size() == positions.size(), "position count");
  Check(result.Labels.size() == samples && result.Speeds.size() == samples, "array sizes");
  std::size_t corrected = 0;
  for (std::size_t i = 0; i < samples; ++i)
  {
    const std::uint8_t label = result.Labels[i];
    Check(label <= 4, "label range");
    corrected += label == 1 || label == 2;
    const double* in = positions.data() + 3 * i;
    const double* out = result.Positions.data() + 3 * i;
    if (result.Missing[i] || label == 0 || label == 4)
    {
      Check(Same(in, out), "untouched samples are unchanged");
    }
    Check(!result.Missing[i] || label == 0, "a missing sample is never labelled");
    if (!result.Missing[i])
    {
      Check(std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]),
        "no NaN reaches a valid sample");
    }
  }
  Check(corrected == result.Totals.CorrectedPoints, "corrected points match the labels");
  Check(
    result.Totals.Twitches + result.Totals.Jumps <= corrected, "every artifact corrects a sample");
  return 0;
}
