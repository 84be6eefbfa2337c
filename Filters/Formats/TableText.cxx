// SPDX-License-Identifier: BSD-3-Clause
#include "TableText.h"

#include "BackgroundThread.h"
#include "JitterError.h"
#include "Units.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>
#include <utility>

namespace jitter
{
namespace detail
{

namespace
{
constexpr std::size_t BlockSize = 1 << 20;
}

TableText::TableText(std::string_view text, const std::string& source)
  : Text(text)
  , Name(source)
{
  this->DropByteOrderMark();
}

TableText::TableText(std::FILE* file, std::size_t size, const std::string& source)
  : Name(source)
  , File(file)
  , FileDone(false)
  , FileSize(size)
{
  this->Refill(BlockSize);
  this->DropByteOrderMark();
}

void TableText::DropByteOrderMark()
{
  if (this->Text.size() >= 3 && std::memcmp(this->Text.data(), "\xEF\xBB\xBF", 3) == 0)
  {
    this->Position = 3; // written by some spreadsheet programs
  }
}

TableText::~TableText()
{
  if (this->Ahead.valid())
  {
    this->Ahead.wait(); // the spare buffer is being read into
  }
}

bool TableText::Refill(std::size_t block)
{
  if (this->FileDone)
  {
    return false;
  }
  const std::size_t kept = this->Text.size() - this->Position;
  const char* const rest = this->Text.data() + this->Position;
  this->Consumed += this->Position;
  if (this->Reports)
  {
    this->Reports->Report(static_cast<double>(this->Consumed), static_cast<double>(this->FileSize));
  }
  this->Position = 0;
  if (this->Ahead.valid())
  {
    return this->TakeReadAhead(rest, kept);
  }
  // Keep what is not consumed yet at the front, then append a block.
  if (kept + block > this->Buffer.size())
  {
    PageBuffer larger(std::max(kept + block, this->Buffer.size() * 2));
    if (kept > 0)
    {
      std::memcpy(larger.data(), rest, kept);
    }
    this->Buffer = std::move(larger);
  }
  else if (kept > 0 && rest != this->Buffer.data())
  {
    std::memmove(this->Buffer.data(), rest, kept);
  }
  const ReadResult read = ReadBlock(this->File, this->Buffer.data() + kept, block);
  return this->Took(read, block, this->Buffer.data(), kept);
}

TableText::ReadResult TableText::ReadBlock(std::FILE* file, char* into, std::size_t bytes)
{
  ReadResult read;
  read.Got = std::fread(into, 1, bytes, file);
  if (read.Got < bytes && std::ferror(file))
  {
    read.Error = errno != 0 ? errno : EIO; // read on this thread: its errno
  }
  return read;
}

bool TableText::Took(const ReadResult& read, std::size_t wanted, const char* text, std::size_t kept)
{
  if (read.Error != 0)
  {
    throw Error(this->Name + ": read error: " + std::strerror(read.Error));
  }
  if (read.Got < wanted)
  {
    this->FileDone = true;
  }
  this->Text = std::string_view(text, kept + read.Got);
  return read.Got > 0;
}

void TableText::StartReadAhead(std::size_t bytes)
{
  if (!this->File || this->FileDone || this->Ahead.valid())
  {
    return;
  }
  if (this->Spare.size() < ReadAheadRoom + bytes)
  {
    this->Spare = PageBuffer(ReadAheadRoom + bytes);
  }
  this->AheadBytes = bytes;
  try
  {
    std::FILE* const file = this->File;
    char* const into = this->Spare.data() + ReadAheadRoom;
    this->Ahead = BackgroundThread::Shared().Start(
      [file, into, bytes] { return ReadBlock(file, into, bytes); });
  }
  catch (const std::system_error&)
  {
    // No thread to be had: the next lines are read when they are asked for.
  }
}

bool TableText::TakeReadAhead(const char* rest, std::size_t kept)
{
  const ReadResult read = this->Ahead.get();
  char* text = this->Spare.data() + ReadAheadRoom;
  if (kept <= ReadAheadRoom)
  {
    text -= kept;
    std::memcpy(text, rest, kept);
  }
  else // a line longer than the room before what was read: both in one buffer
  {
    PageBuffer joined(kept + read.Got);
    std::memcpy(joined.data(), rest, kept);
    std::memcpy(joined.data() + kept, text, read.Got);
    this->Spare = std::move(joined);
    text = this->Spare.data();
  }
  std::swap(this->Buffer, this->Spare);
  return this->Took(read, this->AheadBytes, text, kept);
}

bool TableText::NextLine(std::string_view& line)
{
  std::size_t end = this->Text.find('\n', this->Position);
  while (end == std::string_view::npos && !this->FileDone)
  {
    const std::size_t searched = this->Text.size() - this->Position;
    this->Refill(BlockSize);
    end = this->Text.find('\n', searched);
  }
  if (this->Position >= this->Text.size())
  {
    return false;
  }
  const std::size_t stop = end == std::string_view::npos ? this->Text.size() : end;
  line = this->Text.substr(this->Position, stop - this->Position);
  if (!line.empty() && line.back() == '\r')
  {
    line.remove_suffix(1);
  }
  this->Position = end == std::string_view::npos ? this->Text.size() : end + 1;
  ++this->Line;
  return true;
}

bool TableText::NextLines(std::string_view& lines, std::size_t atLeast)
{
  while (!this->FileDone && this->Text.size() - this->Position < atLeast)
  {
    this->Refill(std::max(atLeast, BlockSize));
  }
  std::size_t cut = this->Text.size();
  while (!this->FileDone)
  {
    const std::string_view at = this->Text.substr(this->Position);
    const std::size_t last = at.rfind('\n');
    if (last != std::string_view::npos)
    {
      cut = this->Position + last + 1;
      break;
    }
    this->Refill(std::max(at.size(), BlockSize)); // one line longer than all at hand
    cut = this->Text.size();
  }
  if (this->Position >= cut)
  {
    return false;
  }
  lines = this->Text.substr(this->Position, cut - this->Position);
  this->Position = cut;
  // The next lines are read from the file while the caller works on these.
  this->StartReadAhead(std::max(atLeast, BlockSize));
  return true;
}

std::string_view TableText::PeekContentLine()
{
  std::size_t start = this->Position;
  std::size_t searched = start; // a long line is searched once, not again at each refill
  while (true)
  {
    const std::size_t end = this->Text.find('\n', searched);
    if (end == std::string_view::npos && !this->FileDone)
    {
      const std::size_t offset = start - this->Position;
      const std::size_t done = this->Text.size() - this->Position;
      this->Refill(BlockSize); // moves the unconsumed text to the front of the buffer
      start = this->Position + offset;
      searched = this->Position + done;
      continue;
    }
    std::string_view line =
      this->Text.substr(start, (end == std::string_view::npos ? this->Text.size() : end) - start);
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    if (!IsBlankLine(line) || end == std::string_view::npos)
    {
      return IsBlankLine(line) ? std::string_view() : line;
    }
    start = end + 1;
    searched = start;
  }
}

std::size_t TableText::BytesLeft() const
{
  if (!this->File)
  {
    return this->Text.size() - this->Position;
  }
  const std::size_t done = this->Consumed + this->Position;
  return this->FileSize > done ? this->FileSize - done : this->Text.size() - this->Position;
}

bool TableText::Empty()
{
  // Only whether anything but blanks comes: a file of one long line (a JSON) is not read
  // whole for it.
  std::size_t at = this->Position;
  while (true)
  {
    for (; at < this->Text.size(); ++at)
    {
      const char c = this->Text[at];
      if (c != ' ' && c != '\t' && c != '\r' && c != '\n')
      {
        return false;
      }
    }
    if (this->FileDone)
    {
      return true;
    }
    const std::size_t offset = at - this->Position;
    this->Refill(BlockSize);
    at = this->Position + offset;
  }
}

void TableText::Fail(std::size_t line, const std::string& what) const
{
  FailAt(this->Name, line, what);
}

void LinePlace::Fail(std::size_t line, const std::string& what) const
{
  FailAt(this->Name, line, what);
}

void FailAt(const std::string& source, std::size_t line, const std::string& what)
{
  std::ostringstream message;
  message << source << ": ";
  if (line > 0)
  {
    message << "line " << line << ": ";
  }
  message << what;
  throw Error(message.str());
}

std::string TimestampOrderProblem(double value, double previous)
{
  return "timestamps must increase strictly, but " + Text(value) + " follows " + Text(previous);
}

bool IsBlankLine(std::string_view line)
{
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

std::string_view Trim(std::string_view s, char delimiter)
{
  auto pad = [delimiter](char c) { return c != delimiter && (c == ' ' || c == '\t' || c == '\r'); };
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

std::vector<std::string_view> Split(std::string_view line, char delimiter)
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

std::string Lower(std::string_view s)
{
  std::string out(s);
  for (char& c : out)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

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

std::pair<std::string_view, int> SplitAxisColumn(std::string_view name)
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

std::string Text(double value)
{
  std::ostringstream s;
  s.precision(17);
  s << value;
  return s.str();
}

NumberText ParseDouble(std::string_view cell, double& value)
{
  if (!cell.empty() && cell.front() == '+')
  {
    cell.remove_prefix(1);
  }
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (cell.empty() || end != cell.data() + cell.size())
  {
    return NumberText::NotANumber;
  }
  if (error == std::errc::result_out_of_range)
  {
    return NumberText::OutOfRange;
  }
  return error == std::errc() ? NumberText::Valid : NumberText::NotANumber;
}

double PerSecondOfUnit(const std::string& name)
{
  const TimeUnitInfo* unit = FindTimeUnit(name);
  return unit ? unit->PerSecond : 1.0;
}

double TimeInFileUnit(double seconds, double perSecond)
{
  if (perSecond == 1.0)
  {
    return seconds;
  }
  // The value in the unit rounded to 1, 2, ... significant digits: the first that reads
  // back to these seconds (timestamps are read as text / per-second count).
  const double inUnit = seconds * perSecond;
  char buffer[40];
  for (int digits = 1; digits <= 17; ++digits)
  {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, inUnit);
    const double rounded = std::strtod(buffer, nullptr);
    if (rounded / perSecond == seconds)
    {
      return rounded;
    }
  }
  return inUnit;
}

} // namespace detail
} // namespace jitter
