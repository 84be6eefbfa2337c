// SPDX-License-Identifier: BSD-3-Clause
#include "JointTableParser.h"

#include "JitterError.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <sstream>
#include <sys/stat.h>

namespace jitter
{
namespace
{

bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r';
}

std::string_view Trim(std::string_view s, char delimiter)
{
  // A tab is a cell separator in tab-separated files, never padding.
  auto pad = [delimiter](char c) { return c != delimiter && IsBlank(c); };
  while (!s.empty() && pad(s.front()))
  {
    s.remove_prefix(1);
  }
  while (!s.empty() && pad(s.back()))
  {
    s.remove_suffix(1);
  }
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
  {
    s = s.substr(1, s.size() - 2);
  }
  return s;
}

std::string Lower(std::string_view s)
{
  std::string out(s);
  for (char& c : out)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// Shows a cell in a message without flooding it when the cell is huge or binary.
std::string Quote(std::string_view s)
{
  std::string out = "'";
  const std::size_t limit = 40;
  for (std::size_t i = 0; i < s.size() && i < limit; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (std::isprint(c))
    {
      out += static_cast<char>(c);
    }
    else
    {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    }
  }
  if (s.size() > limit)
  {
    out += "...";
  }
  return out + "'";
}

class Parser
{
public:
  Parser(std::string_view text, const std::string& source)
    : Text(text)
    , Source(source)
  {
  }

  JointTable Run()
  {
    if (Text.size() >= 3 && std::memcmp(Text.data(), "\xEF\xBB\xBF", 3) == 0)
    {
      Text.remove_prefix(3); // UTF-8 byte-order mark written by some spreadsheet programs
    }
    if (Text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    {
      Fail(0, "the file is empty");
    }
    ReadPreamble();
    ReadRows();
    return std::move(Table);
  }

private:
  [[noreturn]] void Fail(std::size_t line, const std::string& what) const
  {
    std::ostringstream message;
    message << Source << ": ";
    if (line > 0)
    {
      message << "line " << line << ": ";
    }
    message << what;
    throw Error(message.str());
  }

  // Next physical line without its end-of-line characters; false at the end of the text.
  bool NextLine(std::string_view& line)
  {
    if (Position >= Text.size())
    {
      return false;
    }
    const std::size_t end = Text.find('\n', Position);
    const std::size_t stop = end == std::string_view::npos ? Text.size() : end;
    line = Text.substr(Position, stop - Position);
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    Position = end == std::string_view::npos ? Text.size() : end + 1;
    ++LineNumber;
    return true;
  }

  static std::vector<std::string_view> Split(std::string_view line, char delimiter)
  {
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    while (true)
    {
      const std::size_t next = line.find(delimiter, start);
      if (next == std::string_view::npos)
      {
        cells.push_back(Trim(line.substr(start), delimiter));
        return cells;
      }
      cells.push_back(Trim(line.substr(start, next - start), delimiter));
      start = next + 1;
    }
  }

  static bool IsHeaderStart(std::string_view firstCell)
  {
    const std::string key = Lower(firstCell);
    return key == "timestamp" || key == "timestamps";
  }

  void ReadPreamble()
  {
    std::string_view line;
    while (NextLine(line))
    {
      if (Trim(line, '\0').empty())
      {
        continue;
      }
      // The header decides the separator; a metadata line may use either.
      const char delimiter = line.find('\t') != std::string_view::npos ? '\t' : ',';
      const std::vector<std::string_view> cells = Split(line, delimiter);
      if (IsHeaderStart(cells[0]))
      {
        ReadHeader(cells, delimiter);
        return;
      }
      if (cells.size() > 2 || line.find_first_of("\t,") == std::string_view::npos)
      {
        Fail(LineNumber,
          "expected the header row 'Timestamp<TAB><Joint>_X<TAB><Joint>_Y<TAB><Joint>_Z...' "
          "(or 'key<TAB>value' metadata lines before it), found " +
            Quote(line));
      }
      AddMetadata(std::string(cells[0]), std::string(cells[1]));
    }
    Fail(LineNumber, "no header row starting with 'Timestamp' was found");
  }

  void AddMetadata(const std::string& key, const std::string& value)
  {
    if (IsLengthUnitKey(key))
    {
      const std::string unit = CanonicalLengthUnit(value);
      if (unit.empty())
      {
        Fail(LineNumber, "unknown length unit " + Quote(value) + " (expected m, cm or mm)");
      }
      Table.LengthUnit = unit;
      return; // kept as Table.LengthUnit, the one place writers take it from
    }
    Table.Metadata.emplace_back(key, value);
  }

  // Splits "Head_X" into "Head" and axis 0; the axis is -1 when the name has no suffix.
  static std::pair<std::string_view, int> SplitColumn(std::string_view name)
  {
    if (name.size() >= 3)
    {
      const char separator = name[name.size() - 2];
      const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(name.back())));
      if ((separator == '_' || separator == ' ' || separator == '.') && axis >= 'x' && axis <= 'z')
      {
        return { name.substr(0, name.size() - 2), axis - 'x' };
      }
    }
    return { name, -1 };
  }

  void ReadHeader(const std::vector<std::string_view>& cells, char delimiter)
  {
    Table.Delimiter = delimiter;
    HeaderLine = LineNumber;
    const std::size_t columns = cells.size() - 1;
    if (columns == 0)
    {
      Fail(LineNumber, "the header has a Timestamp column but no joint columns");
    }
    std::set<std::string, std::less<>> seen;
    static const char* const axes[3] = { "X", "Y", "Z" };
    for (std::size_t c = 1; c < cells.size(); c += 3)
    {
      const auto [joint, axis] = SplitColumn(cells[c]);
      if (axis != 0 || joint.empty())
      {
        Fail(LineNumber,
          "column " + std::to_string(c + 1) + ": expected a '<Joint>_X' column, found " +
            Quote(cells[c]));
      }
      for (int a = 1; a < 3; ++a)
      {
        const std::size_t column = c + static_cast<std::size_t>(a);
        const std::string expected = std::string(joint) + "_" + axes[a];
        if (column >= cells.size())
        {
          Fail(LineNumber,
            "joint '" + std::string(joint) + "' has no " + axes[a] + " column (expected '" +
              expected + "' as column " + std::to_string(column + 1) + ")");
        }
        const auto [otherJoint, otherAxis] = SplitColumn(cells[column]);
        if (otherAxis != a || otherJoint != joint)
        {
          Fail(LineNumber,
            "column " + std::to_string(column + 1) + ": expected '" + expected + "', found " +
              Quote(cells[column]));
        }
      }
      if (!seen.emplace(joint).second)
      {
        Fail(LineNumber,
          "joint '" + std::string(joint) + "' appears twice in the header (column " +
            std::to_string(c + 1) + ")");
      }
      Table.JointNames.emplace_back(joint);
    }
  }

  double ParseNumber(std::string_view cell, std::size_t column, bool isTime) const
  {
    std::string_view digits = cell;
    if (!digits.empty() && digits.front() == '+')
    {
      digits.remove_prefix(1);
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size())
    {
      if (error == std::errc::result_out_of_range)
      {
        Fail(LineNumber, ColumnName(column) + ": " + Quote(cell) + " is out of range");
      }
      Fail(LineNumber,
        ColumnName(column) + ": " + (cell.empty() ? std::string("empty cell") : Quote(cell)) +
          " is not a number");
    }
    if (std::isinf(value))
    {
      Fail(LineNumber, ColumnName(column) + ": " + Quote(cell) + " is infinite");
    }
    if (isTime && std::isnan(value))
    {
      Fail(LineNumber, ColumnName(column) + ": the timestamp is not a number");
    }
    return value;
  }

  std::string ColumnName(std::size_t column) const
  {
    std::string name = "column " + std::to_string(column + 1) + " (";
    if (column == 0)
    {
      return name + "Timestamp)";
    }
    static const char* const axes[3] = { "_X", "_Y", "_Z" };
    return name + Table.JointNames[(column - 1) / 3] + axes[(column - 1) % 3] + ")";
  }

  void ReadRows()
  {
    const char delimiter = Table.Delimiter;
    const std::size_t expected = 1 + 3 * Table.Joints();
    // A rough row count from the size of the header keeps reallocation rare.
    const std::size_t guess =
      std::min<std::size_t>((Text.size() - Position) / (expected * 8 + 1), 1u << 24);
    Table.Times.reserve(guess);
    Table.Positions.reserve(guess * (expected - 1));
    std::string_view line;
    while (NextLine(line))
    {
      if (line.find_first_not_of(" \t\r") == std::string_view::npos)
      {
        continue;
      }
      std::size_t column = 0;
      std::size_t start = 0;
      while (true)
      {
        const std::size_t next = line.find(delimiter, start);
        const std::string_view cell =
          Trim(line.substr(
                 start, next == std::string_view::npos ? std::string_view::npos : next - start),
            delimiter);
        if (column >= expected)
        {
          Fail(LineNumber,
            "expected " + std::to_string(expected) +
              " cells (Timestamp and 3 per joint), found more");
        }
        const double value = ParseNumber(cell, column, column == 0);
        if (column == 0)
        {
          if (!Table.Times.empty() && !(value > Table.Times.back()))
          {
            std::ostringstream why;
            why.precision(17);
            why << "timestamps must increase strictly, but " << value << " follows "
                << Table.Times.back();
            Fail(LineNumber, why.str());
          }
          Table.Times.push_back(value);
        }
        else
        {
          Table.Positions.push_back(value);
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
        Fail(LineNumber,
          "expected " + std::to_string(expected) + " cells (Timestamp and 3 per joint), found " +
            std::to_string(column));
      }
    }
    if (Table.Times.empty())
    {
      Fail(HeaderLine, "the header is not followed by any data row");
    }
  }

  std::string_view Text;
  const std::string& Source;
  std::size_t Position = 0;
  std::size_t LineNumber = 0;
  std::size_t HeaderLine = 0;
  JointTable Table;
};

} // namespace

JointTable ParseJointTable(std::string_view text, const std::string& source)
{
  return Parser(text, source).Run();
}

std::string ReadWholeFile(const std::string& path)
{
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    throw Error(path + ": cannot open: " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode))
  {
    throw Error(path + ": is a directory, not a file");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(
    std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file)
  {
    throw Error(path + ": cannot open: " + std::strerror(errno));
  }
  std::string content;
  if (S_ISREG(info.st_mode) && info.st_size > 0)
  {
    content.reserve(static_cast<std::size_t>(info.st_size));
  }
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof(buffer), file.get())) > 0)
  {
    content.append(buffer, got);
  }
  if (std::ferror(file.get()))
  {
    throw Error(path + ": read error: " + std::strerror(errno));
  }
  return content;
}

JointTable ReadJointTableFile(const std::string& path)
{
  return ParseJointTable(ReadWholeFile(path), path);
}

} // namespace jitter
