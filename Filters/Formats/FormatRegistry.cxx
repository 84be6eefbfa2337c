// SPDX-License-Identifier: BSD-3-Clause
#include "FormatRegistry.h"

#include "FrameFolder.h"
#include "JitterError.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>

namespace jitter
{

namespace
{

std::string Extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  return detail::Lower(std::string_view(path).substr(dot + 1));
}

// Whether the first line holds a byte no text export has: a NUL, or a control character
// other than tab, carriage return and form feed.
bool StartsWithBinary(std::string_view head)
{
  const std::string_view line = head.substr(0, head.find('\n'));
  return std::any_of(line.begin(), line.end(),
    [](char c)
    {
      const auto byte = static_cast<unsigned char>(c);
      return (byte < 0x20 && c != '\t' && c != '\r' && c != '\f') || byte == 0x7f;
    });
}

JointTable ReadAnyFormat(FormatInput& input)
{
  if (input.Text().Empty())
  {
    input.Text().Fail(0, "the file is empty");
  }
  // The format is told by the content, not by the file name: each export starts with its
  // own signature.
  const Format* format = FormatOfContent(input.Head());
  if (!format && StartsWithBinary(input.Head()))
  {
    // Not a table with a typo in its header: say what the reader would have taken.
    const std::string_view head = input.Head();
    input.Text().Fail(0, "not a recording the reader knows (a table, a Qualisys TSV, a TRC, "
                         "a C3D, a JSON, an XLSX or a MAT file): it starts with binary data, " +
                           detail::Quote(head.substr(0, std::min<std::size_t>(head.size(), 16))));
  }
  return (format ? *format : WideTableFormat()).Read(input);
}

} // namespace

FormatInput::FormatInput(std::string_view content, const std::string& name)
  : Source(name)
  , Lines(std::make_unique<detail::TableText>(content, this->Source))
{
}

void FormatInput::SetProgress(const Progress* progress)
{
  this->Reports = progress;
  this->Lines->SetProgress(progress);
}

FormatInput::FormatInput(const std::string& path)
  : Source(path)
  , FilePath(path)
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
  this->File = std::fopen(path.c_str(), "rb");
  if (!this->File)
  {
    throw Error(path + ": cannot open: " + std::strerror(errno));
  }
  try
  {
    // Parsed as it is read: the text of a long recording is never held whole.
    this->Lines = std::make_unique<detail::TableText>(
      this->File, S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0, this->Source);
  }
  catch (...)
  {
    std::fclose(this->File);
    throw;
  }
}

FormatInput::~FormatInput()
{
  this->Lines.reset();
  if (this->File)
  {
    std::fclose(this->File);
  }
}

namespace detail
{
std::string FirstKey(std::string_view head)
{
  std::size_t start = 0;
  while (start < head.size())
  {
    std::size_t end = head.find('\n', start);
    std::string_view line =
      head.substr(start, (end == std::string_view::npos ? head.size() : end) - start);
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    if (!IsBlankLine(line))
    {
      return Lower(Trim(line.substr(0, line.find_first_of("\t,")), '\t'));
    }
    if (end == std::string_view::npos)
    {
      break;
    }
    start = end + 1;
  }
  return std::string();
}
} // namespace detail

const std::vector<const Format*>& Formats()
{
  // The wide table claims last: its signature (a Timestamp header) may follow metadata
  // lines, while the exports' signatures open the file.
  static const std::vector<const Format*> formats = { &C3dFormat(), &XlsxFormat(), &MatFormat(),
    &ToolboxJsonFormat(), &TrcFormat(), &QualisysTsvFormat(), &WideTableFormat() };
  return formats;
}

const Format* FormatOfContent(std::string_view head)
{
  for (const Format* format : Formats())
  {
    if (format->Claims(head))
    {
      return format;
    }
  }
  return nullptr;
}

const Format& FormatForWriting(const std::string& path)
{
  const std::string extension = Extension(path);
  for (const Format* format : Formats())
  {
    const auto& written = format->WriteExtensions;
    if (format->OpenWriter && std::find(written.begin(), written.end(), extension) != written.end())
    {
      return *format;
    }
  }
  return WideTableFormat();
}

JointTable ParseJointTable(std::string_view content, const std::string& source)
{
  FormatInput input(content, source);
  return ReadAnyFormat(input);
}

JointTable ReadJointTableFile(const std::string& path, const Progress* progress)
{
  if (IsFrameFolderPath(path))
  {
    return ReadFrameFolder(path, progress);
  }
  FormatInput input(path);
  input.SetProgress(progress);
  return ReadAnyFormat(input);
}

bool CanReadJointTableFile(const std::string& path)
{
  try
  {
    if (IsFrameFolderPath(path))
    {
      const std::vector<std::string> frames = FrameFiles(path);
      return CanReadJointTableFile(frames.front());
    }
    FormatInput input(path);
    return FormatOfContent(input.Head()) != nullptr;
  }
  catch (const Error&)
  {
    return false;
  }
}

void ConvertTimes(JointTable& table, const std::string& choice, const std::string& source)
{
  const TimeUnitInfo* unit = nullptr;
  if (choice == "auto")
  {
    unit = table.TimeUnitStated ? &TimeUnitTable[0]
                                : &DetectTimeUnit(table.Times.data(), table.Times.size());
  }
  else if (!(unit = FindTimeUnit(choice)))
  {
    std::string names = "auto";
    for (const TimeUnitInfo& entry : TimeUnitTable)
    {
      names += std::string(", ") + entry.Name;
    }
    throw Error(source + ": unknown time unit '" + choice + "' (expected " + names + ")");
  }
  table.TimeUnit = unit->Name;
  if (unit->PerSecond == 1.0)
  {
    return; // seconds already, exactly
  }
  for (std::size_t p = 0; p < table.Times.size(); ++p)
  {
    const double raw = table.Times[p];
    table.Times[p] = raw / unit->PerSecond;
    if (p > 0 && !(table.Times[p] > table.Times[p - 1]))
    {
      throw Error(source + ": timestamps in " + unit->Label +
                  " must increase strictly in seconds, "
                  "but pose " +
                  std::to_string(p) + " (" + detail::Text(raw) + ") gives " +
                  detail::Text(table.Times[p]) + " s after " + detail::Text(table.Times[p - 1]) +
                  " s");
    }
  }
}

std::unique_ptr<RecordingWriter> OpenRecordingWriter(
  const std::string& path, const JointTable& description)
{
  if (IsFrameFolderTarget(path))
  {
    return OpenFrameFolderWriter(path, description);
  }
  return FormatForWriting(path).OpenWriter(path, description);
}

void WriteJointTableFile(const std::string& path, const JointTable& table)
{
  const std::unique_ptr<RecordingWriter> writer = OpenRecordingWriter(path, table);
  const std::size_t count = 3 * table.Joints();
  // All rows at once: a format may format them in parallel (the same file as row by row).
  writer->WriteRows(table.Times.data(), table.Positions.data(), table.Poses(), count, count);
  writer->Commit();
}

} // namespace jitter
