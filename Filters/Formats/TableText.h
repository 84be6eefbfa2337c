// SPDX-License-Identifier: BSD-3-Clause
// Line-by-line access to the text of a table file, and what every text format's parser
// shares: cells, numbers, coordinates and timestamps, errors that name the file and line.
// Internal to the formats library.
#ifndef TableText_h
#define TableText_h

#include "HugePages.h"
#include "Progress.h"

#include <cstddef>
#include <cstdio>
#include <future>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jitter
{
namespace detail
{

class TableText
{
public:
  // Text already in memory. A leading UTF-8 byte-order mark is dropped.
  TableText(std::string_view text, const std::string& source);
  // Text read from an open file as it is consumed, a block at a time, so that a file of any
  // size is parsed without holding its text. `size` is the file's size if known (for
  // estimates only). The file is not closed here.
  TableText(std::FILE* file, std::size_t size, const std::string& source);
  // Waits for a read still under way; the file is not closed here.
  ~TableText();
  TableText(const TableText&) = delete;
  TableText& operator=(const TableText&) = delete;

  // The next physical line without its end-of-line characters; false at the end. The
  // line stays valid until the next call.
  bool NextLine(std::string_view& line);
  // The next whole lines at hand, with their end-of-line characters: at least `atLeast`
  // bytes of text (or the rest of it) are brought in first, and the lines end at the last
  // line end among them, or with the line that starts there if none ends; false at the end. They
  // stay valid until the next call. From a file, the text after them is read on a thread of its own
  // meanwhile. Their first line is number LineNumber() + 1: the caller, which splits them, says how
  // many there were with SkipLineNumbers().
  bool NextLines(std::string_view& lines, std::size_t atLeast);
  void SkipLineNumbers(std::size_t lines) { this->Line += lines; }
  // The first line that is not blank, without consuming it; empty at the end.
  std::string_view PeekContentLine();
  // 1-based number of the line NextLine() returned last.
  std::size_t LineNumber() const { return this->Line; }
  // About how much text is left (exact in memory; from the file size otherwise).
  std::size_t BytesLeft() const;
  // Whether only white space is left.
  bool Empty();
  // The text at hand that is not consumed yet: all of it in memory, at least the first
  // block of a file. For telling the formats apart before parsing.
  std::string_view Head() const { return this->Text.substr(this->Position); }
  const std::string& Source() const { return this->Name; }
  // Told the bytes of the file read so far, block by block (nothing for text in memory);
  // its Stopped goes through the parser. Null for none.
  void SetProgress(const Progress* progress) { this->Reports = progress; }

  // Throws jitter::Error "<source>: line N: <what>" (no line part when line is 0).
  [[noreturn]] void Fail(std::size_t line, const std::string& what) const;

private:
  struct ReadResult
  {
    std::size_t Got = 0;
    int Error = 0; // errno of a failed read
  };
  static ReadResult ReadBlock(std::FILE* file, char* into, std::size_t bytes);
  // Reads the next `block` bytes of the file after the unconsumed text (or takes those
  // read ahead); false at the end.
  bool Refill(std::size_t block);
  // Text becomes the `kept` bytes at `text` and what was read after them.
  bool Took(const ReadResult& read, std::size_t wanted, const char* text, std::size_t kept);
  void StartReadAhead(std::size_t bytes);
  bool TakeReadAhead(const char* rest, std::size_t kept);
  void DropByteOrderMark();

  // Room before the text read ahead for the end of the lines before it (a partial line):
  // longer lines than that take a copy.
  static constexpr std::size_t ReadAheadRoom = std::size_t(256) << 10;

  std::string_view Text; // what is at hand: all of it in memory, a window of a file
  const std::string& Name;
  std::size_t Position = 0; // in Text
  std::size_t Line = 0;
  std::FILE* File = nullptr;
  bool FileDone = true;
  std::size_t FileSize = 0;
  std::size_t Consumed = 0; // bytes of the file before Text
  // Holds Text when reading a file; neither is zeroed before it is read into. The spare
  // one is read into ahead, then they change places.
  PageBuffer Buffer;
  PageBuffer Spare;
  std::size_t AheadBytes = 0;
  std::future<ReadResult> Ahead; // after the buffers: waited for before they go
  const Progress* Reports = nullptr;
};

// Where a line is, for the messages of a parser that is not reading it from a TableText
// (a block of lines parsed apart): the same interface as TableText's.
class LinePlace
{
public:
  LinePlace(const std::string& source, std::size_t line)
    : Name(source)
    , Line(line)
  {
  }
  std::size_t LineNumber() const { return this->Line; }
  void SetLineNumber(std::size_t line) { this->Line = line; }
  const std::string& Source() const { return this->Name; }
  [[noreturn]] void Fail(std::size_t line, const std::string& what) const;

private:
  const std::string& Name;
  std::size_t Line;
};

// Throws jitter::Error "<source>: line N: <what>" (no line part when line is 0).
[[noreturn]] void FailAt(const std::string& source, std::size_t line, const std::string& what);

bool IsBlankLine(std::string_view line);
// Drops padding spaces (and one pair of surrounding double quotes); a tab is padding only
// when it is not the delimiter.
std::string_view Trim(std::string_view cell, char delimiter);
std::vector<std::string_view> Split(std::string_view line, char delimiter);
std::string Lower(std::string_view text);
// A cell as shown in a message: quoted, at most 40 characters, unprintable bytes escaped.
std::string Quote(std::string_view text);
// "Head_X", "Head X", "Head.x" -> ("Head", 0); the axis is -1 without such a suffix.
std::pair<std::string_view, int> SplitAxisColumn(std::string_view name);
// A number as shown in a message: 17 significant digits, so that distinct values differ.
std::string Text(double value);

enum class NumberText
{
  Valid,
  NotANumber,
  OutOfRange
};
// Parses the whole cell as a double (a leading '+' allowed).
NumberText ParseDouble(std::string_view cell, double& value);

// Shared by the parsers: a coordinate is finite, or NaN for a missing sample; anything else
// is an error naming the line and the column. `describe` names the column, and is only
// called for the message. `text` says where the line is: a TableText or a LinePlace.
template<typename Place, typename Describe>
double ParseCoordinate(const Place& text, std::string_view cell, Describe describe)
{
  double value = 0.0;
  switch (ParseDouble(cell, value))
  {
    case NumberText::Valid:
      break;
    case NumberText::OutOfRange:
      text.Fail(text.LineNumber(), describe() + ": " + Quote(cell) + " is out of range");
    case NumberText::NotANumber:
      text.Fail(text.LineNumber(),
        describe() + ": " +
          (cell.empty() ? std::string("empty cell is not a number (a missing sample "
                                      "is written NaN)")
                        : Quote(cell) + " is not a number"));
  }
  if (value - value != 0.0 && value == value) // infinite, not NaN
  {
    text.Fail(text.LineNumber(), describe() + ": " + Quote(cell) + " is infinite");
  }
  return value;
}

// Per second of the time unit called `name` (Units.h), 1 for seconds or an unknown name.
double PerSecondOfUnit(const std::string& name);

// A timestamp in seconds back in a file's unit (`perSecond` of them a second): the value
// with the fewest significant digits that reads back to the same seconds, so that a file
// read in milliseconds is written with the values it had (33, not 33.000000000000007).
double TimeInFileUnit(double seconds, double perSecond);

// Why a timestamp cannot follow the one before it.
std::string TimestampOrderProblem(double value, double previous);

// A timestamp: a finite number greater than the one before (`previous`, null for the first).
template<typename Place, typename Describe>
double ParseTimestamp(
  const Place& text, std::string_view cell, Describe describe, const double* previous)
{
  const double value = ParseCoordinate(text, cell, describe);
  if (value != value)
  {
    text.Fail(text.LineNumber(), describe() + ": the timestamp is not a number");
  }
  if (previous && !(value > *previous))
  {
    text.Fail(text.LineNumber(), TimestampOrderProblem(value, *previous));
  }
  return value;
}

template<typename Place, typename Describe>
double ParseTimestamp(
  const Place& text, std::string_view cell, Describe describe, const std::vector<double>& times)
{
  return ParseTimestamp(text, cell, describe, times.empty() ? nullptr : &times.back());
}

} // namespace detail
} // namespace jitter

#endif
