// SPDX-License-Identifier: BSD-3-Clause
// Qualisys Track Manager's TSV export of 3D marker data: a block of `KEY<TAB>value...`
// lines (NO_OF_FRAMES, FREQUENCY, MARKER_NAMES, ..., DATA_INCLUDED), usually a
// `Frame Time <Marker> X <Marker> Y <Marker> Z ...` row, then one row per frame, in mm.
#include "Format.h"

#include <charconv>
#include <set>

namespace jitter
{
namespace detail
{
namespace
{

bool ParseCount(std::string_view cell, long long& value)
{
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return !cell.empty() && error == std::errc() && end == cell.data() + cell.size() && value >= 0;
}

class QualisysTsv
{
public:
  explicit QualisysTsv(TableText& text)
    : Text(text)
  {
  }

  JointTable Run()
  {
    this->Table.Format = "qtm";
    this->Table.TimeUnitStated = true;
    this->Table.LengthUnit = "mm"; // QTM exports marker positions in millimetres
    this->ReadHeaderBlock();
    this->ReadRows();
    this->Check();
    return std::move(this->Table);
  }

private:
  void ReadHeaderBlock()
  {
    std::string_view line;
    while (this->Text.NextLine(line))
    {
      if (IsBlankLine(line))
      {
        continue;
      }
      const std::vector<std::string_view> cells = Split(line, '\t');
      double number = 0.0;
      if (ParseDouble(cells[0], number) == NumberText::Valid)
      {
        this->Pending = line; // data starts without a column header row
        break;
      }
      const std::string key = Lower(cells[0]);
      if (key == "frame")
      {
        this->ReadColumnRow(cells);
        break;
      }
      this->ReadKey(key, cells);
    }
    if (this->Table.JointNames.empty())
    {
      if (this->MarkerNames.empty())
      {
        this->Text.Fail(this->Text.LineNumber(),
          "a Qualisys TSV export needs MARKER_NAMES or a 'Frame Time <Marker> X ...' row");
      }
      this->Table.JointNames = this->MarkerNames;
    }
  }

  void ReadKey(const std::string& key, const std::vector<std::string_view>& cells)
  {
    const std::size_t line = this->Text.LineNumber();
    const std::string_view value = cells.size() > 1 ? cells[1] : std::string_view();
    if (key == "no_of_frames" || key == "no_of_markers")
    {
      long long count = 0;
      if (!ParseCount(value, count))
      {
        this->Text.Fail(
          line, std::string(cells[0]) + " must be a whole number, found " + Quote(value));
      }
      (key == "no_of_frames" ? this->DeclaredFrames : this->DeclaredMarkers) = count;
    }
    else if (key == "frequency")
    {
      if (ParseDouble(value, this->Frequency) != NumberText::Valid || !(this->Frequency > 0.0) ||
          this->Frequency - this->Frequency != 0.0)
      {
        this->Text.Fail(line, "FREQUENCY must be a positive number of Hz, found " + Quote(value));
      }
    }
    else if (key == "marker_names")
    {
      this->MarkerNames.clear(); // a repeated line replaces the names
      std::set<std::string, std::less<>> seen;
      for (std::size_t c = 1; c < cells.size(); ++c)
      {
        if (cells[c].empty() && c + 1 == cells.size())
        {
          break; // a trailing tab
        }
        if (cells[c].empty() || !seen.emplace(cells[c]).second)
        {
          this->Text.Fail(line, "MARKER_NAMES: marker " + std::to_string(c) +
                                  (cells[c].empty() ? std::string(" has no name")
                                                    : " " + Quote(cells[c]) + " appears twice"));
        }
        this->MarkerNames.emplace_back(cells[c]);
      }
    }
    else if (key == "data_included" && Lower(value) != "3d")
    {
      this->Text.Fail(
        line, "DATA_INCLUDED is " + Quote(value) + "; only 3D marker data can be read");
    }
  }

  void ReadColumnRow(const std::vector<std::string_view>& cells)
  {
    const std::size_t line = this->Text.LineNumber();
    if (cells.size() < 2 || Lower(cells[1]) != "time")
    {
      this->Text.Fail(line, "expected 'Frame<TAB>Time<TAB><Marker> X...', found " +
                              Quote(cells.size() > 1 ? cells[1] : cells[0]) + " as column 2");
    }
    std::size_t end = cells.size();
    if (end > 2 && cells[end - 1].empty())
    {
      --end; // a trailing tab
    }
    if ((end - 2) % 3 != 0 || end == 2)
    {
      this->Text.Fail(
        line, "expected three columns (X, Y, Z) per marker after Frame and Time, found " +
                std::to_string(end - 2) + " columns");
    }
    for (std::size_t c = 2; c < end; c += 3)
    {
      const auto [name, axis] = SplitAxisColumn(cells[c]);
      for (int a = 0; a < 3; ++a)
      {
        const auto [other, otherAxis] = SplitAxisColumn(cells[c + static_cast<std::size_t>(a)]);
        if (otherAxis != a || other != name || name.empty())
        {
          this->Text.Fail(line, "column " + std::to_string(c + 1 + static_cast<std::size_t>(a)) +
                                  ": expected '" + std::string(name) + " " + "XYZ"[a] +
                                  "', found " + Quote(cells[c + static_cast<std::size_t>(a)]));
        }
      }
      (void)axis;
      this->Table.JointNames.emplace_back(name);
    }
    this->HasFrameAndTime = true;
    if (!this->MarkerNames.empty() && this->MarkerNames != this->Table.JointNames)
    {
      this->Text.Fail(line, "the marker columns do not match MARKER_NAMES");
    }
  }

  void ReadRow(std::string_view line)
  {
    const std::vector<std::string_view> cells = Split(line, '\t');
    const std::size_t joints = this->Table.Joints();
    std::size_t count = cells.size();
    if (count > 1 && cells[count - 1].empty())
    {
      --count; // a trailing tab
    }
    // Without a column row, rows hold either Frame and Time before the coordinates, or
    // only the coordinates (the time then follows from FREQUENCY): the first row decides.
    if (this->Table.Times.empty() && !this->HasFrameAndTime)
    {
      this->HasFrameAndTime = count == 2 + 3 * joints;
    }
    const bool withTime = this->HasFrameAndTime;
    const std::size_t expected = (withTime ? 2 : 0) + 3 * joints;
    if (count != expected)
    {
      this->Text.Fail(this->Text.LineNumber(), "expected " + std::to_string(expected) + " cells (" +
                                                 (withTime ? "Frame, Time and " : "") +
                                                 "3 per marker), found " + std::to_string(count));
    }
    std::size_t c = 0;
    if (withTime)
    {
      c = 2;
      this->Table.Times.push_back(ParseTimestamp(
        this->Text, cells[1], [] { return std::string("column 2 (Time)"); }, this->Table.Times));
    }
    else
    {
      if (!(this->Frequency > 0.0))
      {
        this->Text.Fail(
          this->Text.LineNumber(), "rows without a Time column need FREQUENCY in the header");
      }
      this->Table.Times.push_back(static_cast<double>(this->Table.Times.size()) / this->Frequency);
    }
    for (; c < expected; ++c)
    {
      const std::size_t m = (c - (withTime ? 2 : 0)) / 3;
      const std::size_t a = (c - (withTime ? 2 : 0)) % 3;
      this->Table.Positions.push_back(ParseCoordinate(this->Text, cells[c],
        [&]
        {
          return "column " + std::to_string(c + 1) + " (" + this->Table.JointNames[m] + " " +
                 "XYZ"[a] + ")";
        }));
    }
  }

  void ReadRows()
  {
    if (!this->Pending.empty())
    {
      this->ReadRow(this->Pending);
    }
    std::string_view line;
    while (this->Text.NextLine(line))
    {
      if (!IsBlankLine(line))
      {
        this->ReadRow(line);
      }
    }
    if (this->Table.Times.empty())
    {
      this->Text.Fail(this->Text.LineNumber(), "the header is not followed by any data row");
    }
  }

  void Check()
  {
    const auto rows = static_cast<long long>(this->Table.Poses());
    if (this->DeclaredFrames >= 0 && this->DeclaredFrames != rows)
    {
      this->Table.Warnings.push_back(this->Text.Source() + ": NO_OF_FRAMES says " +
                                     std::to_string(this->DeclaredFrames) + " but the file has " +
                                     std::to_string(rows) + " data rows; the rows are used");
    }
    const auto markers = static_cast<long long>(this->Table.Joints());
    if (this->DeclaredMarkers >= 0 && this->DeclaredMarkers != markers)
    {
      this->Table.Warnings.push_back(
        this->Text.Source() + ": NO_OF_MARKERS says " + std::to_string(this->DeclaredMarkers) +
        " but " + std::to_string(markers) + " markers are named; the named markers are used");
    }
  }

  TableText& Text;
  JointTable Table;
  std::vector<std::string> MarkerNames;
  long long DeclaredFrames = -1;
  long long DeclaredMarkers = -1;
  double Frequency = 0.0;
  bool HasFrameAndTime = false;
  std::string_view Pending;
};

} // namespace
} // namespace detail

namespace
{

bool ClaimsQualisysTsv(std::string_view head)
{
  return detail::FirstKey(head) == "no_of_frames";
}

JointTable ReadQualisysTsv(FormatInput& input)
{
  return detail::QualisysTsv(input.Text()).Run();
}

} // namespace

const Format& QualisysTsvFormat()
{
  // Read only: corrected recordings are written as wide tables.
  static const Format format{ "qtm", "Qualisys Track Manager TSV export", { "tsv" },
    &ClaimsQualisysTsv, &ReadQualisysTsv, {}, nullptr };
  return format;
}

} // namespace jitter
