// SPDX-License-Identifier: BSD-3-Clause
// The Xlsx format's place in the registry. Reading and writing it come in their own change;
// until then no content is taken for it.
#include "Format.h"

#include "JitterError.h"

namespace jitter
{
namespace
{
bool ClaimsXlsx(std::string_view)
{
  return false;
}

JointTable ReadXlsx(FormatInput& input)
{
  throw Error(input.Name() + ": reading Xlsx files is not available in this build");
}
} // namespace

const Format& XlsxFormat()
{
  static const Format format{ "xlsx", "Xlsx", { "xlsx" }, &ClaimsXlsx, &ReadXlsx, {}, nullptr };
  return format;
}
} // namespace jitter
