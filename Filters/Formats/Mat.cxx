// SPDX-License-Identifier: BSD-3-Clause
// The Mat format's place in the registry. Reading and writing it come in their own change;
// until then no content is taken for it.
#include "Format.h"

#include "JitterError.h"

namespace jitter
{
namespace
{
bool ClaimsMat(std::string_view)
{
  return false;
}

JointTable ReadMat(FormatInput& input)
{
  throw Error(input.Name() + ": reading Mat files is not available in this build");
}
} // namespace

const Format& MatFormat()
{
  static const Format format{ "mat", "Mat", { "mat" }, &ClaimsMat, &ReadMat, {}, nullptr };
  return format;
}
} // namespace jitter
