// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for one format (JITTER_FUZZ_FORMAT, the function that gives it) or,
// without it, for every format through the detection of the registry:
// any input must either parse or throw jitter::Error, and a table that parses must write
// and read back to the same joints, times and coordinates.
#include "Format.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "Units.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{

jitter::JointTable Parse(const std::string& text)
{
  static const std::string source = "fuzz";
#ifdef JITTER_FUZZ_FORMAT
  jitter::FormatInput input(text, source);
  return jitter::JITTER_FUZZ_FORMAT().Read(input); // the one format
#else
  return jitter::ParseJointTable(text, source); // detection, then any format
#endif
}

bool SameNumber(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof(double)) == 0;
}

void Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "round trip broken: %s\n", what);
    std::abort();
  }
}

// What the writer may refuse, naming it, of a table a format read: a metadata line or a
// joint name (a C3D label, say) that would not read back as they are.
bool IsNamedRefusal(const jitter::Error& error)
{
  const std::string what = error.what();
  return what.rfind("the table: cannot write the metadata key ", 0) == 0 ||
         what.rfind("the table: cannot write the joint name", 0) == 0;
}

void CheckRoundTrip(const jitter::JointTable& table, char delimiter)
{
  std::string written;
  try
  {
    written = jitter::FormatJointTable(table, delimiter);
  }
  catch (const jitter::Error& error)
  {
    Check(IsNamedRefusal(error), "only a metadata line or a joint name is refused");
    return;
  }
  jitter::JointTable back;
  try
  {
    back = jitter::ParseJointTable(written, "fuzz round trip");
  }
  catch (const jitter::Error& error)
  {
    std::fprintf(stderr, "%s\n", error.what());
    Check(false, "a written table reads back");
  }
  Check(back.JointNames == table.JointNames, "joint names");
  Check(back.LengthUnit == table.LengthUnit, "length unit");
  Check(back.Times.size() == table.Times.size(), "pose count");
  for (std::size_t i = 0; i < table.Times.size(); ++i)
  {
    Check(SameNumber(back.Times[i], table.Times[i]), "timestamps");
  }
  for (std::size_t i = 0; i < table.Positions.size(); ++i)
  {
    Check(SameNumber(back.Positions[i], table.Positions[i]), "coordinates");
  }
  // Every key in its order; the unit key says the unit; a value keeps its text (its tabs
  // become the separator of a table that is not tab-separated).
  Check(back.Metadata.size() >= table.Metadata.size(), "metadata count");
  for (std::size_t i = 0; i < table.Metadata.size(); ++i)
  {
    const auto& [key, value] = table.Metadata[i];
    Check(back.Metadata[i].first == key, "metadata keys");
    if (!jitter::IsLengthUnitKey(key))
    {
      std::string expected = value;
      if (delimiter != '\t')
      {
        std::replace(expected.begin(), expected.end(), '\t', delimiter);
      }
      Check(back.Metadata[i].second == expected, "metadata values");
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  jitter::JointTable table;
  try
  {
    table = Parse(text);
  }
  catch (const jitter::Error&)
  {
    return 0; // refused with a message: the expected outcome for most inputs
  }
  Check(table.Joints() > 0 && table.Poses() > 0, "an accepted table is not empty");
  Check(table.Positions.size() == table.Poses() * table.Joints() * 3, "coordinate count");
  for (std::size_t p = 1; p < table.Poses(); ++p)
  {
    Check(table.Times[p] > table.Times[p - 1], "timestamps increase");
  }
  for (const double value : table.Positions)
  {
    Check(!std::isinf(value), "no infinite coordinate");
  }

  // Written with a tab and with the table's own separator: either it reads back the same,
  // metadata included, or the writer refuses a metadata line or a joint name it names,
  // before writing.
  for (const char delimiter : { '\t', table.Delimiter })
  {
    CheckRoundTrip(table, delimiter);
  }
  return 0;
}
