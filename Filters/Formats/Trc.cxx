// SPDX-License-Identifier: BSD-3-Clause
// TRC marker files (OpenSim, Motion Analysis): a `PathFileType` line, a line of keys
// (DataRate, CameraRate, NumFrames, NumMarkers, Units, ...) and one of their values, the
// `Frame# Time <Marker> ...` row, the `X1 Y1 Z1 ...` row, then one row per frame. An empty
// coordinate cell, or a row that stops early, is a missing sample (NaN).
#include "Format.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace jitter
{
namespace detail
{
namespace
{

class Trc
{
public:
  explicit Trc(TableText& text)
    : Text(text)
  {
  }

  JointTable Run()
  {
    this->Table.Format = "trc";
    this->Table.TimeUnitStated = true;
    this->ReadHeader();
    this->ReadRows();
    return std::move(this->Table);
  }

private:
  std::string_view NextContentLine(const char* what)
  {
    std::string_view line;
    while (this->Text.NextLine(line))
    {
      if (!IsBlankLine(line))
      {
        return line;
      }
    }
    this->Text.Fail(this->Text.LineNumber(), std::string("the file ends before ") + what);
  }

  void ReadHeader()
  {
    NextContentLine("its PathFileType line");
    const std::vector<std::string_view> keys = Split(NextContentLine("the header keys"), '\t');
    const std::size_t keyLine = this->Text.LineNumber();
    const std::vector<std::string_view> values = Split(NextContentLine("the header values"), '\t');
    std::map<std::string, std::string_view> header;
    for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i)
    {
      header[Lower(keys[i])] = values[i];
    }
    if (header.count("units"))
    {
      this->Table.LengthUnit = CanonicalLengthUnit(std::string(header["units"]));
      if (this->Table.LengthUnit.empty())
      {
        this->Text.Fail(this->Text.LineNumber(),
          "unknown Units " + Quote(header["units"]) + " (expected m, cm or mm)");
      }
    }
    else
    {
      this->Text.Fail(keyLine, "the header has no Units key: add Units to this line and the "
                               "coordinates' unit (mm, cm or m) under it");
    }
    auto count = [&](const char* key) -> long long
    {
      long long value = -1;
      const auto found = header.find(key);
      if (found != header.end())
      {
        const std::string_view cell = found->second;
        const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
        if (error != std::errc() || end != cell.data() + cell.size() || value < 0)
        {
          this->Text.Fail(this->Text.LineNumber(), std::string("the header value of ") + key +
                                                     " must be a whole number, found " +
                                                     Quote(cell));
        }
      }
      return value;
    };
    this->DeclaredFrames = count("numframes");
    const long long declaredMarkers = count("nummarkers");

    const std::vector<std::string_view> names = Split(NextContentLine("the marker names"), '\t');
    const std::size_t line = this->Text.LineNumber();
    if (names.size() < 3 || Lower(names[0]) != "frame#" || Lower(names[1]) != "time")
    {
      this->Text.Fail(line, "expected 'Frame#<TAB>Time<TAB><Marker>...', found " + Quote(names[0]));
    }
    std::set<std::string, std::less<>> seen;
    for (std::size_t c = 2; c < names.size(); ++c)
    {
      if (names[c].empty())
      {
        continue;
      }
      if ((c - 2) % 3 != 0)
      {
        this->Text.Fail(line, "column " + std::to_string(c + 1) + ": marker " + Quote(names[c]) +
                                " is not at the start of an X, Y, Z triple");
      }
      if (!seen.emplace(names[c]).second)
      {
        this->Text.Fail(line, "marker " + Quote(names[c]) + " appears twice");
      }
      this->Table.JointNames.emplace_back(names[c]);
    }
    if (this->Table.JointNames.empty())
    {
      this->Text.Fail(line, "no marker names");
    }
    if (declaredMarkers >= 0 && declaredMarkers != static_cast<long long>(this->Table.Joints()))
    {
      this->Table.Warnings.push_back(
        this->Text.Source() + ": NumMarkers says " + std::to_string(declaredMarkers) + " but " +
        std::to_string(this->Table.Joints()) + " markers are named; the named markers are used");
    }
    // The X1 Y1 Z1 ... row: only checked to be there.
    const std::vector<std::string_view> axes = Split(NextContentLine("the X1 Y1 Z1 row"), '\t');
    if (axes.size() < 3 || Lower(axes[2]).rfind('x', 0) != 0)
    {
      this->Text.Fail(this->Text.LineNumber(),
        "expected the row of axes under the marker names (two empty cells under Frame# and "
        "Time, then X1, Y1, Z1, X2, ...), found " +
          Quote(axes.size() > 2 ? axes[2]
                : axes.empty()  ? std::string_view()
                                : axes.back()) +
          " as its " + (axes.size() > 2 ? "third cell" : "last cell"));
    }
  }

  void ReadRows()
  {
    const std::size_t joints = this->Table.Joints();
    const std::size_t expected = 2 + 3 * joints;
    const double missing = std::numeric_limits<double>::quiet_NaN();
    std::string_view line;
    while (this->Text.NextLine(line))
    {
      if (IsBlankLine(line))
      {
        continue;
      }
      std::vector<std::string_view> cells = Split(line, '\t');
      while (cells.size() > expected && cells.back().empty())
      {
        cells.pop_back();
      }
      if (cells.size() > expected)
      {
        this->Text.Fail(this->Text.LineNumber(),
          "expected at most " + std::to_string(expected) +
            " cells (Frame#, Time and 3 per marker), found " + std::to_string(cells.size()));
      }
      if (cells.size() < 2)
      {
        this->Text.Fail(this->Text.LineNumber(), "a data row needs at least Frame# and Time");
      }
      this->Table.Times.push_back(ParseTimestamp(
        this->Text, cells[1], [] { return std::string("column 2 (Time)"); }, this->Table.Times));
      for (std::size_t c = 2; c < expected; ++c)
      {
        const std::size_t m = (c - 2) / 3;
        if (c >= cells.size() || cells[c].empty())
        {
          this->Table.Positions.push_back(missing);
          continue;
        }
        this->Table.Positions.push_back(ParseCoordinate(this->Text, cells[c],
          [&]
          {
            return "column " + std::to_string(c + 1) + " (" + this->Table.JointNames[m] + " " +
                   "XYZ"[(c - 2) % 3] + ")";
          }));
      }
    }
    if (this->Table.Times.empty())
    {
      this->Text.Fail(this->Text.LineNumber(), "the header is not followed by any data row");
    }
    const auto rows = static_cast<long long>(this->Table.Poses());
    if (this->DeclaredFrames >= 0 && this->DeclaredFrames != rows)
    {
      this->Table.Warnings.push_back(this->Text.Source() + ": NumFrames says " +
                                     std::to_string(this->DeclaredFrames) + " but the file has " +
                                     std::to_string(rows) + " data rows; the rows are used");
    }
  }

  TableText& Text;
  JointTable Table;
  long long DeclaredFrames = -1;
};

} // namespace
} // namespace detail

namespace
{

bool ClaimsTrc(std::string_view head)
{
  return detail::FirstKey(head) == "pathfiletype";
}

JointTable ReadTrc(FormatInput& input)
{
  return detail::Trc(input.Text()).Run();
}

} // namespace

const Format& TrcFormat()
{
  // Read only: corrected recordings are written as wide tables.
  static const Format format{ "trc", "TRC (OpenSim, Motion Analysis)", { "trc" }, &ClaimsTrc,
    &ReadTrc, {}, nullptr };
  return format;
}

} // namespace jitter
