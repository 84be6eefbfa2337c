// SPDX-License-Identifier: BSD-3-Clause
// The parser of each file format the joint-table reader knows. Internal to the core:
// ParseJointTable() picks one from the content of the file.
#ifndef FormatParsers_h
#define FormatParsers_h

#include "JointTable.h"
#include "TableText.h"

#include <string>
#include <vector>

namespace jitter
{
namespace detail
{

// Wide tables: metadata lines, `Timestamp <Joint>_X <Joint>_Y <Joint>_Z ...`, rows.
JointTable ParseWideTable(TableText& text);
// Qualisys Track Manager TSV export (millimetres).
JointTable ParseQualisysTsv(TableText& text);
// OpenSim / Motion Analysis TRC.
JointTable ParseTrc(TableText& text);

// Shared by the parsers: a coordinate is finite, or NaN for a missing sample; anything else
// is an error naming the line and the column. `describe` names the column, and is only
// called for the message.
template<typename Describe>
double ParseCoordinate(const TableText& text, std::string_view cell, Describe describe)
{
  double value = 0.0;
  switch (ParseDouble(cell, value))
  {
    case NumberText::Valid:
      break;
    case NumberText::OutOfRange:
      text.Fail(text.LineNumber(), describe() + ": " + Quote(cell) + " is out of range");
    case NumberText::NotANumber:
      text.Fail(text.LineNumber(), describe() + ": " +
                                     (cell.empty() ? std::string("empty cell") : Quote(cell)) +
                                     " is not a number");
  }
  if (value - value != 0.0 && value == value) // infinite, not NaN
  {
    text.Fail(text.LineNumber(), describe() + ": " + Quote(cell) + " is infinite");
  }
  return value;
}

// A timestamp: a finite number greater than the one before.
template<typename Describe>
double ParseTimestamp(
  const TableText& text, std::string_view cell, Describe describe, const std::vector<double>& times)
{
  const double value = ParseCoordinate(text, cell, describe);
  if (value != value)
  {
    text.Fail(text.LineNumber(), describe() + ": the timestamp is not a number");
  }
  if (!times.empty() && !(value > times.back()))
  {
    text.Fail(text.LineNumber(),
      "timestamps must increase strictly, but " + Text(value) + " follows " + Text(times.back()));
  }
  return value;
}

} // namespace detail
} // namespace jitter

#endif
