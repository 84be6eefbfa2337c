// SPDX-License-Identifier: BSD-3-Clause
// Line-by-line access to the text of a table file, and the cell helpers every format's
// parser shares. Internal to the core.
#ifndef TableText_h
#define TableText_h

#include <cstddef>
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
  // A leading UTF-8 byte-order mark is dropped.
  TableText(std::string_view text, const std::string& source);

  // The next physical line without its end-of-line characters; false at the end.
  bool NextLine(std::string_view& line);
  // The first line that is not blank, without consuming it; empty at the end.
  std::string_view PeekContentLine() const;
  // 1-based number of the line NextLine() returned last.
  std::size_t LineNumber() const { return this->Line; }
  std::size_t BytesLeft() const { return this->Text.size() - this->Position; }
  bool Empty() const;
  const std::string& Source() const { return this->Name; }

  // Throws jitter::Error "<source>: line N: <what>" (no line part when line is 0).
  [[noreturn]] void Fail(std::size_t line, const std::string& what) const;

private:
  std::string_view Text;
  const std::string& Name;
  std::size_t Position = 0;
  std::size_t Line = 0;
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
