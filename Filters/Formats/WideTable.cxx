// SPDX-License-Identifier: BSD-3-Clause
// Wide joint tables, as the reference toolbox and spreadsheets write them: optional
// `key<TAB>value` metadata lines, a `Timestamp <Joint>_X <Joint>_Y <Joint>_Z ...` header
// (tab or comma separated), then one row per pose.
#include "AtomicFile.h"
#include "BackgroundThread.h"
#include "Blocks.h"
#include "Format.h"
#include "FormatRegistry.h"
#include "HugePages.h"
#include "JitterError.h"
#include "ShortestNumber.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <memory>
#include <new>
#include <set>
#include <system_error>

namespace jitter
{
namespace detail
{
namespace
{

bool IsHeaderStart(std::string_view firstCell)
{
  const std::string key = Lower(firstCell);
  return key == "timestamp" || key == "timestamps";
}

// Tab, else semicolon (the reference toolbox's CSV separator where the decimal mark is a
// comma; its numbers still use a dot), else comma.
char DelimiterOf(std::string_view line)
{
  return line.find('\t') != std::string_view::npos  ? '\t'
         : line.find(';') != std::string_view::npos ? ';'
                                                    : ',';
}

// A line before the header is a `key<sep>value...` metadata line, unless it has several
// values that look like a table: joint columns after a misspelt Timestamp, or a data row
// with no header before it.
bool IsMetadataLine(const std::vector<std::string_view>& cells)
{
  if (cells.size() <= 2)
  {
    return true;
  }
  double number = 0.0;
  return SplitAxisColumn(cells[1]).second < 0 && ParseDouble(cells[0], number) != NumberText::Valid;
}

// Whether the reader stops at this line before the header, as not a metadata line.
bool IsTableLikeLine(std::string_view line)
{
  return line.find_first_of("\t,;") == std::string_view::npos ||
         !IsMetadataLine(Split(line, DelimiterOf(line)));
}

// A metadata line's key and value, once the header has told the table's separator: a line
// holding it is `key<sep>value...`, any other is split at its own (a tab, say, in a
// comma-separated table). A key with several values keeps them all, as the reference
// toolbox does (a list): the rest of the line after the key, as it is.
std::pair<std::string, std::string> SplitMetadataLine(std::string_view line, char separator)
{
  const char delimiter =
    line.find(separator) != std::string_view::npos ? separator : DelimiterOf(line);
  const std::size_t end = line.find(delimiter);
  return { std::string(Trim(line.substr(0, end), delimiter)),
    std::string(Trim(line.substr(end + 1), delimiter)) };
}

class WideTable
{
public:
  explicit WideTable(TableText& text)
    : Text(text)
  {
  }

  JointTable Run()
  {
    this->Table.Format = "table";
    this->ReadPreamble();
    this->ReadRows();
    return std::move(this->Table);
  }

private:
  void ReadPreamble()
  {
    std::string_view line;
    while (this->Text.NextLine(line))
    {
      if (IsBlankLine(line))
      {
        continue;
      }
      const char delimiter = DelimiterOf(line);
      const std::vector<std::string_view> cells = Split(line, delimiter);
      if (IsHeaderStart(cells[0]))
      {
        this->ReadHeader(cells, delimiter);
        this->ReadMetadata();
        return;
      }
      if (IsTableLikeLine(line))
      {
        this->Text.Fail(this->Text.LineNumber(),
          "expected the header row 'Timestamp<TAB><Joint>_X<TAB><Joint>_Y<TAB><Joint>_Z...' "
          "(or 'key<TAB>value' metadata lines before it), found " +
            Quote(line));
      }
      this->Preamble.emplace_back(this->Text.LineNumber(), std::string(line));
    }
    this->Text.Fail(this->Text.LineNumber(), "no header row starting with 'Timestamp' was found");
  }

  // The metadata lines, split once the header has told the table's separator. A key met
  // again takes its later value at its first place, as the toolbox's dictionary does.
  void ReadMetadata()
  {
    for (const auto& [number, line] : this->Preamble)
    {
      const std::pair<std::string, std::string> cells =
        SplitMetadataLine(line, this->Table.Delimiter);
      const std::string& key = cells.first;
      const std::string& value = cells.second;
      if (IsLengthUnitKey(key))
      {
        const std::string unit = CanonicalLengthUnit(value);
        if (unit.empty())
        {
          this->Text.Fail(
            number, "unknown length unit " + Quote(value) + " (expected m, cm or mm)");
        }
        this->Table.LengthUnit = unit;
      }
      if (!SetMetadata(this->Table, key, value))
      {
        this->Table.Warnings.push_back(this->Text.Source() + ": line " + std::to_string(number) +
                                       ": the metadata key " + Quote(key) +
                                       " appears again; its later value is kept");
      }
    }
  }

  void ReadHeader(const std::vector<std::string_view>& cells, char delimiter)
  {
    const std::size_t line = this->Text.LineNumber();
    this->Table.Delimiter = delimiter;
    this->HeaderLine = line;
    if (cells.size() == 1)
    {
      this->Text.Fail(line, "the header has a Timestamp column but no joint columns");
    }
    std::set<std::string, std::less<>> seen;
    static const char* const axes[3] = { "X", "Y", "Z" };
    for (std::size_t c = 1; c < cells.size(); c += 3)
    {
      const auto [joint, axis] = SplitAxisColumn(cells[c]);
      if (axis != 0 || joint.empty())
      {
        this->Text.Fail(line, "column " + std::to_string(c + 1) +
                                ": expected a '<Joint>_X' column, found " + Quote(cells[c]));
      }
      for (int a = 1; a < 3; ++a)
      {
        const std::size_t column = c + static_cast<std::size_t>(a);
        const std::string expected = std::string(joint) + "_" + axes[a];
        if (column >= cells.size())
        {
          this->Text.Fail(line, "joint '" + std::string(joint) + "' has no " + axes[a] +
                                  " column (expected '" + expected + "' as column " +
                                  std::to_string(column + 1) + ")");
        }
        const auto [otherJoint, otherAxis] = SplitAxisColumn(cells[column]);
        if (otherAxis != a || otherJoint != joint)
        {
          this->Text.Fail(line, "column " + std::to_string(column + 1) + ": expected '" + expected +
                                  "', found " + Quote(cells[column]));
        }
      }
      if (!seen.emplace(joint).second)
      {
        this->Text.Fail(line, "joint '" + std::string(joint) +
                                "' appears twice in the header (column " + std::to_string(c + 1) +
                                ")");
      }
      this->Table.JointNames.emplace_back(joint);
    }
  }

  std::string ColumnName(std::size_t column) const
  {
    std::string name = "column " + std::to_string(column + 1) + " (";
    if (column == 0)
    {
      return name + "Timestamp)";
    }
    static const char* const axes[3] = { "_X", "_Y", "_Z" };
    return name + this->Table.JointNames[(column - 1) / 3] + axes[(column - 1) % 3] + ")";
  }

  // Lines of rows parsed apart: a chunk of the text is cut into blocks at line ends, each
  // block's rows are counted, then parsed into their place, blocks perhaps at once.
  struct RowBlock
  {
    std::string_view Text; // whole lines
    std::size_t Lines = 0;
    std::size_t Rows = 0;
    std::size_t FirstLine = 0; // the number of its first line
    std::size_t FirstRow = 0;  // the index of its first row in the table
    // The first error in the block, if any.
    bool Failed = false;
    std::string Error;
    // The line of the block's first row, and whether its timestamp was read: the order of
    // the timestamps across blocks is checked once all are parsed.
    std::size_t FirstRowLine = 0;
    bool FirstTimeRead = false;
  };

  static constexpr std::size_t ChunkBytes = std::size_t(8) << 20;
  static constexpr std::size_t BlockBytes = std::size_t(256) << 10;

  static void CutIntoBlocks(std::string_view chunk, std::vector<RowBlock>& blocks)
  {
    blocks.clear();
    std::size_t start = 0;
    while (start < chunk.size())
    {
      std::size_t stop = start + BlockBytes;
      if (stop >= chunk.size())
      {
        stop = chunk.size();
      }
      else
      {
        const std::size_t end = chunk.find('\n', stop);
        stop = end == std::string_view::npos ? chunk.size() : end + 1;
      }
      blocks.emplace_back();
      blocks.back().Text = chunk.substr(start, stop - start);
      start = stop;
    }
  }

  // Calls each(line) for every line of `text`, without its end-of-line characters.
  template<typename Each>
  static void ForEachLine(std::string_view text, Each each)
  {
    std::size_t start = 0;
    while (start < text.size())
    {
      const void* found = std::memchr(text.data() + start, '\n', text.size() - start);
      const std::size_t end =
        found ? static_cast<std::size_t>(static_cast<const char*>(found) - text.data())
              : text.size();
      std::string_view line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r')
      {
        line.remove_suffix(1);
      }
      each(line);
      start = end + 1;
    }
  }

  static bool IsBlankRow(std::string_view line)
  {
    const char first = line.empty() ? ' ' : line.front();
    return (first == ' ' || first == '\t' || first == '\r') && IsBlankLine(line);
  }

  static void CountRows(RowBlock& block)
  {
    ForEachLine(block.Text,
      [&block](std::string_view line)
      {
        ++block.Lines;
        block.Rows += IsBlankRow(line) ? 0 : 1;
      });
  }

  // A row whose cells are plain numbers between single separators, as written by the
  // writers of tables: parsed without trimming. False for anything else, left to ParseRow.
  bool ParseRowFast(
    std::string_view line, double* time, double* coordinates, const double* previous) const
  {
    const char delimiter = this->Table.Delimiter;
    const std::size_t expected = 1 + 3 * this->Table.Joints();
    const char* at = line.data();
    const char* const end = at + line.size();
    for (std::size_t column = 0; column < expected; ++column)
    {
      double value = 0.0;
      const auto [stop, error] = std::from_chars(at, end, value);
      const bool last = column + 1 == expected;
      if (error != std::errc() || stop == at ||
          (last ? stop != end : (stop == end || *stop != delimiter)))
      {
        return false;
      }
      if (value - value != 0.0 && value == value)
      {
        return false; // infinite: ParseRow says so
      }
      if (column == 0)
      {
        if (value != value || (previous && !(value > *previous)))
        {
          return false;
        }
        *time = value;
      }
      else
      {
        coordinates[column - 1] = value;
      }
      at = stop + 1;
    }
    return true;
  }

  // Any row: cells trimmed, every problem reported with its line and column.
  void ParseRow(const LinePlace& place, std::string_view line, double* time, double* coordinates,
    const double* previous, bool& timeRead) const
  {
    const char delimiter = this->Table.Delimiter;
    const std::size_t expected = 1 + 3 * this->Table.Joints();
    std::size_t column = 0;
    std::size_t start = 0;
    while (true)
    {
      const std::size_t next = line.find(delimiter, start);
      const std::string_view cell = Trim(
        line.substr(start, next == std::string_view::npos ? std::string_view::npos : next - start),
        delimiter);
      if (column >= expected)
      {
        place.Fail(place.LineNumber(),
          "expected " + std::to_string(expected) +
            " cells (Timestamp and 3 per joint), found more (a separator at the end of a "
            "line starts one more)");
      }
      auto describe = [this, column] { return this->ColumnName(column); };
      if (column == 0)
      {
        *time = ParseTimestamp(place, cell, describe, previous);
        timeRead = true;
      }
      else
      {
        coordinates[column - 1] = ParseCoordinate(place, cell, describe);
      }
      ++column;
      if (next == std::string_view::npos)
      {
        break;
      }
      start = next + 1;
    }
    if (column != expected)
    {
      place.Fail(place.LineNumber(), "expected " + std::to_string(expected) +
                                       " cells (Timestamp and 3 per joint), found " +
                                       std::to_string(column));
    }
  }

  void ParseBlock(RowBlock& block)
  {
    const std::size_t width = 3 * this->Table.Joints();
    LinePlace place(this->Text.Source(), block.FirstLine);
    std::size_t row = block.FirstRow;
    try
    {
      ForEachLine(block.Text,
        [&](std::string_view line)
        {
          if (!IsBlankRow(line))
          {
            const bool first = row == block.FirstRow;
            double* time = this->Table.Times.data() + row;
            double* coordinates = this->Table.Positions.data() + row * width;
            // The block's first row is checked against the one before once all are read.
            const double* previous = first ? nullptr : time - 1;
            if (first)
            {
              block.FirstRowLine = place.LineNumber();
            }
            bool otherRow = false;
            bool& timeRead = first ? block.FirstTimeRead : otherRow;
            if (this->ParseRowFast(line, time, coordinates, previous))
            {
              timeRead = true;
            }
            else
            {
              this->ParseRow(place, line, time, coordinates, previous, timeRead);
            }
            ++row;
          }
          place.SetLineNumber(place.LineNumber() + 1);
        });
    }
    catch (const Error& error)
    {
      block.Failed = true;
      block.Error = error.what();
    }
  }

  void ReadRows()
  {
    const std::size_t width = 3 * this->Table.Joints();
    // A rough row count from the size of the rest keeps reallocation rare.
    const std::size_t guess =
      std::min<std::size_t>(this->Text.BytesLeft() / ((width + 1) * 8 + 1), std::size_t(1) << 24);
    this->Table.Times.reserve(guess);
    this->Table.Positions.reserve(guess * width);
    AdviseHugePages(this->Table.Positions.data(), guess * width * sizeof(double));
    std::vector<RowBlock> blocks;
    std::string_view chunk;
    while (this->Text.NextLines(chunk, ChunkBytes))
    {
      CutIntoBlocks(chunk, blocks);
      RunBlocks(blocks.size(), [&blocks](std::size_t b) { CountRows(blocks[b]); });
      std::size_t line = this->Text.LineNumber() + 1;
      std::size_t rows = this->Table.Times.size();
      for (RowBlock& block : blocks)
      {
        block.FirstLine = line;
        block.FirstRow = rows;
        line += block.Lines;
        rows += block.Rows;
      }
      this->Text.SkipLineNumbers(line - (this->Text.LineNumber() + 1));
      this->Table.Times.resize(rows);
      // The new rows' pages are cleared by the kernel on every thread before resize()
      // writes its zeros there; within the room reserved, the vector does not move.
      const std::size_t before = this->Table.Positions.size();
      if (rows * width <= this->Table.Positions.capacity())
      {
        PopulatePagesInBlocks(
          this->Table.Positions.data() + before, (rows * width - before) * sizeof(double));
      }
      this->Table.Positions.resize(rows * width);
      RunBlocks(blocks.size(), [this, &blocks](std::size_t b) { this->ParseBlock(blocks[b]); });
      this->ReportFirstProblem(blocks);
    }
    if (this->Table.Times.empty())
    {
      this->Text.Fail(this->HeaderLine, "the header is not followed by any data row");
    }
  }

  // The first problem in the file's order, as reading the rows one by one would meet it:
  // a block's first timestamp not after the one before comes before the rest of its row.
  void ReportFirstProblem(const std::vector<RowBlock>& blocks) const
  {
    const std::vector<double>& times = this->Table.Times;
    for (const RowBlock& block : blocks)
    {
      if (block.FirstTimeRead && block.FirstRow > 0 &&
          !(times[block.FirstRow] > times[block.FirstRow - 1]))
      {
        this->Text.Fail(block.FirstRowLine,
          TimestampOrderProblem(times[block.FirstRow], times[block.FirstRow - 1]));
      }
      if (block.Failed)
      {
        throw Error(block.Error);
      }
    }
  }

  TableText& Text;
  std::vector<std::pair<std::size_t, std::string>> Preamble; // metadata lines and their numbers
  std::size_t HeaderLine = 0;
  JointTable Table;
};

} // namespace
} // namespace detail

namespace
{

// Why a metadata line cannot be written, so that the reader would not give back this key
// and value; empty when it can. The reader's own rules judge the line.
std::string UnwritableMetadata(
  const std::string& key, const std::string& value, const std::string& line, char delimiter)
{
  if (line.find('\n') != std::string::npos)
  {
    return "holds a line break";
  }
  if (detail::IsBlankLine(line))
  {
    return "and its value are empty";
  }
  if (detail::IsHeaderStart(detail::Split(line, detail::DelimiterOf(line))[0]))
  {
    return "would be read as the header";
  }
  if (detail::IsTableLikeLine(line))
  {
    return "would be read as a row of the table (" + detail::Quote(line) + ")";
  }
  const std::pair<std::string, std::string> back = detail::SplitMetadataLine(line, delimiter);
  if (back.first != key || back.second != value)
  {
    return "would read back as the key " + detail::Quote(back.first) + " with the value " +
           detail::Quote(back.second);
  }
  return {};
}

// Each joint's columns are read back by the reader itself, with a row of zeros: a name it
// would not give back (a separator or a line break in it, blanks around it, as names from
// C3D labels may have) is refused, naming it, before anything is written.
void CheckJointNamesReadBack(
  const std::vector<std::string>& names, char delimiter, const std::string& name)
{
  static const std::string source = "the header";
  for (const std::string& joint : names)
  {
    std::string probe = "Timestamp";
    for (const char* axis : { "_X", "_Y", "_Z" })
    {
      probe += delimiter;
      probe += joint;
      probe += axis;
    }
    probe += "\n0";
    for (int axis = 0; axis < 3; ++axis)
    {
      probe += delimiter;
      probe += '0';
    }
    std::string back;
    try
    {
      detail::TableText text(probe, source);
      const JointTable table = detail::WideTable(text).Run();
      back = table.JointNames.size() == 1 ? table.JointNames[0] : std::string();
    }
    catch (const Error&)
    {
    }
    if (back != joint)
    {
      throw Error(
        name + ": cannot write the joint name " + detail::Quote(joint) + " in a table header" +
        (back.empty() ? std::string(" separated by ") + detail::Quote(std::string(1, delimiter))
                      : ": it would read back as " + detail::Quote(back)));
    }
  }
}

// Another format's signature in the header would have the file read as that format: a
// first key that opens a TRC or Qualisys export, or a first line that opens a zip archive
// with a later line that looks like a workbook part. The key refused is the one whose line
// completes the claim; the first key when only the whole header makes it.
void CheckReadAsATable(std::string_view header, const JointTable& table, const std::string& name)
{
  const Format* claimed = FormatOfContent(header);
  if (claimed == &WideTableFormat() || table.Metadata.empty())
  {
    return;
  }
  std::size_t blamed = 0;
  std::size_t end = 0;
  for (std::size_t i = 0; i < table.Metadata.size(); ++i)
  {
    end = header.find('\n', end) + 1;
    const Format* early = FormatOfContent(header.substr(0, end));
    if (early && early != &WideTableFormat())
    {
      blamed = i;
      claimed = early;
      break;
    }
  }
  std::string readAs = "of no format the reader knows";
  if (claimed)
  {
    const bool vowel = std::strchr("AEIOUaeiou", claimed->Description[0]) != nullptr;
    readAs = std::string(vowel ? "read as an " : "read as a ") + claimed->Description;
  }
  throw Error(name + ": cannot write the metadata key " +
              detail::Quote(table.Metadata[blamed].first) + ": it would make the file " + readAs);
}

// Metadata lines, in their order, then the header. Each line is `key<sep>value` with the
// table's own separator, as the reference toolbox writes and reads them; the length-unit
// key says the table's unit, and is added after the others when the unit is not metres.
// A value of several cells read from a tab-separated table keeps them as cells.
void AppendHeader(
  std::string& out, const JointTable& table, char delimiter, const std::string& name)
{
  const std::size_t start = out.size();
  bool unitWritten = false;
  std::string line;
  for (const auto& [key, given] : table.Metadata)
  {
    const bool unitKey = IsLengthUnitKey(key);
    std::string value = unitKey ? table.LengthUnit : given;
    if (delimiter != '\t')
    {
      std::replace(value.begin(), value.end(), '\t', delimiter);
    }
    line = key;
    line += delimiter;
    line += value;
    std::string problem = UnwritableMetadata(key, value, line, delimiter);
    // The first line is where the formats are told apart: the reader drops a UTF-8
    // byte-order mark that opens a file, and a control character is a C3D's first byte.
    if (problem.empty() && out.size() == start)
    {
      const auto first = static_cast<unsigned char>(line[0]);
      if (line.rfind("\xEF\xBB\xBF", 0) == 0)
      {
        problem = "starts with a byte-order mark, which the reader drops at the start of a file";
      }
      else if (first < 0x20 && first != '\t')
      {
        problem = "starts with a control character, which would read as a C3D file's first byte";
      }
    }
    if (!problem.empty())
    {
      throw Error(
        name + ": cannot write the metadata key " + detail::Quote(key) + ": it " + problem);
    }
    out += line;
    out += '\n';
    unitWritten = unitWritten || unitKey;
  }
  if (!unitWritten && table.LengthUnit != "m")
  {
    out += "LengthUnit";
    out += delimiter;
    out += table.LengthUnit;
    out += '\n';
  }
  CheckJointNamesReadBack(table.JointNames, delimiter, name);
  out += "Timestamp";
  for (const std::string& joint : table.JointNames)
  {
    for (const char* axis : { "_X", "_Y", "_Z" })
    {
      out += delimiter;
      out += joint;
      out += axis;
    }
  }
  out += '\n';
  CheckReadAsATable(std::string_view(out).substr(start), table, name);
}

// The file's own time unit: timestamps are written back as they were read.
double PerSecondOf(const JointTable& table)
{
  return detail::PerSecondOfUnit(table.TimeUnit);
}

// The most a row of `count` coordinates takes, with the room the last number's writing
// may touch past its end.
std::size_t RowRoom(std::size_t count)
{
  return (count + 1) * (LongestShortestNumber + 1) + ShortestNumberRoom;
}

// Writes a row at `at`, which has RowRoom(count) bytes, and returns where it ends.
char* FormatRow(char* at, double time, double perSecond, const double* coordinates,
  std::size_t count, char delimiter)
{
  at = WriteShortest(at, detail::TimeInFileUnit(time, perSecond));
  for (std::size_t i = 0; i < count; ++i)
  {
    *at++ = delimiter;
    at = WriteShortest(at, coordinates[i]);
  }
  *at++ = '\n';
  return at;
}

void AppendRow(std::string& out, double time, double perSecond, const double* coordinates,
  std::size_t count, char delimiter)
{
  // Room for the longest row, written in place, then cut to what it took.
  const std::size_t start = out.size();
  out.resize(start + RowRoom(count));
  char* const end = FormatRow(out.data() + start, time, perSecond, coordinates, count, delimiter);
  out.resize(static_cast<std::size_t>(end - out.data()));
}

// The text of a batch of blocks of rows, each block formatted into its own room: one buffer
// that is never cleared, since every byte written out is formatted first.
struct TextBlocks
{
  PageBuffer Data;
  std::size_t Room = 0; // of a block
  std::vector<std::size_t> Sizes;

  void Reserve(std::size_t blocks, std::size_t room)
  {
    if (blocks * room > this->Data.size())
    {
      this->Data = PageBuffer(blocks * room);
    }
    this->Room = room;
    this->Sizes.assign(blocks, 0);
  }
  char* Block(std::size_t b) const { return this->Data.data() + b * this->Room; }
  std::string_view Text(std::size_t b) const { return { this->Block(b), this->Sizes[b] }; }
};

bool EndsWith(const std::string& text, const std::string& suffix)
{
  if (text.size() < suffix.size())
  {
    return false;
  }
  return std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(),
    [](char wanted, char actual)
    { return std::tolower(static_cast<unsigned char>(actual)) == wanted; });
}

// Rows formatted straight into the file's buffer.
class WideTableWriter : public RecordingWriter
{
public:
  WideTableWriter(const std::string& path, const JointTable& description)
    : File(path)
    , Delimiter(DelimiterForPath(path))
    , PerSecond(PerSecondOf(description))
  {
    AppendHeader(this->File.Pending(), description, this->Delimiter, path);
    this->File.Wrote();
  }

  ~WideTableWriter() override { this->FinishWriting(std::nothrow); }

  void WriteRow(double time, const double* coordinates, std::size_t count) override
  {
    this->FinishWriting();
    AppendRow(this->File.Pending(), time, this->PerSecond, coordinates, count, this->Delimiter);
    this->File.Wrote();
  }

  void WriteRows(const double* times, const double* coordinates, std::size_t rows,
    std::size_t stride, std::size_t count) override
  {
    // Blocks of rows formatted apart, perhaps at once, then written in order: a batch of
    // them at a time, so that the text held stays small. A batch is written on a thread
    // of its own while the next one is formatted (two sets of blocks in turn), the last
    // one while the caller goes on to its next rows.
    constexpr std::size_t BlockBytes = std::size_t(512) << 10;
    constexpr std::size_t BlocksPerBatch = 16;
    const std::size_t rowRoom = RowRoom(count);
    const std::size_t rowsPerBlock = std::max<std::size_t>(1, BlockBytes / rowRoom);
    for (std::size_t done = 0; done < rows; this->NextSet ^= 1)
    {
      TextBlocks& formatted = this->Sets[this->NextSet];
      if (formatted.Room != rowsPerBlock * rowRoom)
      {
        // New room for this set (its first batch, or rows of another width): rare enough
        // to wait first for the other set's batch being written.
        this->FinishWriting();
        formatted.Reserve(BlocksPerBatch, rowsPerBlock * rowRoom);
      }
      const std::size_t batchRows = std::min(rows - done, rowsPerBlock * BlocksPerBatch);
      const std::size_t blocks = (batchRows + rowsPerBlock - 1) / rowsPerBlock;
      RunBlocks(blocks,
        [&, done](std::size_t b)
        {
          const std::size_t from = done + b * rowsPerBlock;
          const std::size_t to = std::min(done + batchRows, from + rowsPerBlock);
          char* const start = formatted.Block(b);
          char* at = start;
          for (std::size_t r = from; r < to; ++r)
          {
            at = FormatRow(
              at, times[r], this->PerSecond, coordinates + r * stride, count, this->Delimiter);
          }
          formatted.Sizes[b] = static_cast<std::size_t>(at - start);
        });
      this->FinishWriting(); // the batch before (or its failure thrown here)
      auto write = [this, &formatted, blocks]
      {
        for (std::size_t b = 0; b < blocks; ++b)
        {
          this->File.WriteText(formatted.Text(b));
        }
      };
      try
      {
        this->Writing = BackgroundThread::Shared().Start(write);
      }
      catch (const std::system_error&)
      {
        write(); // no thread to be had: written here
      }
      done += batchRows;
    }
  }

  void Commit() override
  {
    this->FinishWriting();
    this->File.Commit();
  }

private:
  AtomicFile File;
  char Delimiter;
  double PerSecond;
  TextBlocks Sets[2]; // formatted rows, the two used in turn
  std::size_t NextSet = 0;
  std::future<void> Writing; // of the last batch, waited for before anything else goes

  void FinishWriting()
  {
    if (this->Writing.valid())
    {
      this->Writing.get();
    }
  }
  // For the destructor: a writer abandoned on a failure leaves nothing behind anyway.
  void FinishWriting(std::nothrow_t) noexcept
  {
    if (this->Writing.valid())
    {
      this->Writing.wait();
    }
  }
};

bool ClaimsWideTable(std::string_view head)
{
  // A `Timestamp` header on one of the first lines, after metadata lines if any.
  std::size_t start = 0;
  while (start < head.size())
  {
    while (start < head.size() && (head[start] == ' ' || head[start] == '\r'))
    {
      ++start;
    }
    const std::string_view rest = head.substr(start, 9);
    if (detail::Lower(rest) == "timestamp")
    {
      return true;
    }
    const std::size_t end = head.find('\n', start);
    if (end == std::string_view::npos)
    {
      break;
    }
    start = end + 1;
  }
  return false;
}

JointTable ReadWideTable(FormatInput& input)
{
  return detail::WideTable(input.Text()).Run();
}

std::unique_ptr<RecordingWriter> OpenWideTableWriter(
  const std::string& path, const JointTable& description)
{
  return std::make_unique<WideTableWriter>(path, description);
}

} // namespace

char DelimiterForPath(const std::string& path)
{
  return EndsWith(path, ".csv") ? ',' : '\t';
}

std::string FormatJointTable(const JointTable& table, char delimiter)
{
  const std::size_t count = 3 * table.Joints();
  std::string out;
  out.reserve(64 + table.Poses() * (1 + count) * 22);
  AppendHeader(out, table, delimiter, "the table");
  const double perSecond = PerSecondOf(table);
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    AppendRow(out, table.Times[p], perSecond, table.Positions.data() + p * count, count, delimiter);
  }
  return out;
}

const Format& WideTableFormat()
{
  static const Format format{ "table", "joint table", { "tsv", "csv", "txt" }, &ClaimsWideTable,
    &ReadWideTable, { "tsv", "csv", "txt" }, &OpenWideTableWriter };
  return format;
}

} // namespace jitter
