// SPDX-License-Identifier: BSD-3-Clause
// Line-by-line access to the text of a table file, and the cell helpers every format's
// parser shares. Internal to the core.
#ifndef TableText_h
#define TableText_h

#include <cstddef>
#include <cstdio>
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

  // The next physical line without its end-of-line characters; false at the end. The
  // line stays valid until the next call.
  bool NextLine(std::string_view& line);
  // The first line that is not blank, without consuming it; empty at the end.
  std::string_view PeekContentLine();
  // 1-based number of the line NextLine() returned last.
  std::size_t LineNumber() const { return this->Line; }
  // About how much text is left (exact in memory; from the file size otherwise).
  std::size_t BytesLeft() const;
  // Whether only white space is left.
  bool Empty();
  const std::string& Source() const { return this->Name; }

  // Throws jitter::Error "<source>: line N: <what>" (no line part when line is 0).
  [[noreturn]] void Fail(std::size_t line, const std::string& what) const;

private:
  // Reads the next block of the file after the unconsumed text; false at the end of file.
  bool Refill();
  void DropByteOrderMark();

  std::string_view Text; // what is at hand: all of it in memory, a window of a file
  const std::string& Name;
  std::size_t Position = 0; // in Text
  std::size_t Line = 0;
  std::FILE* File = nullptr;
  bool FileDone = true;
  std::size_t FileSize = 0;
  std::size_t Consumed = 0; // bytes of the file before Text
  std::string Buffer;       // holds Text when reading a file
};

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

} // namespace detail
} // namespace jitter

#endif
