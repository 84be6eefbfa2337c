// SPDX-License-Identifier: BSD-3-Clause
#include "JointTableWriter.h"

#include "JitterError.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace jitter
{
namespace
{

void AppendNumber(std::string& out, double value)
{
  char buffer[32];
  // Without a precision, to_chars writes the shortest representation that round-trips.
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void AppendHeader(std::string& out, const JointTable& table, char delimiter)
{
  for (const auto& [key, value] : table.Metadata)
  {
    if (IsLengthUnitKey(key))
    {
      continue; // Table.LengthUnit is authoritative
    }
    // Metadata lines always use a tab: the reader accepts it in any table, and a value
    // may hold commas.
    out += key;
    out += '\t';
    out += value;
    out += '\n';
  }
  if (table.LengthUnit != "m")
  {
    out += "LengthUnit\t";
    out += table.LengthUnit;
    out += '\n';
  }
  out += "Timestamp";
  for (const std::string& name : table.JointNames)
  {
    for (const char* axis : { "_X", "_Y", "_Z" })
    {
      out += delimiter;
      out += name;
      out += axis;
    }
  }
  out += '\n';
}

void AppendRow(
  std::string& out, double time, const double* coordinates, std::size_t count, char delimiter)
{
  AppendNumber(out, time);
  for (std::size_t i = 0; i < count; ++i)
  {
    out += delimiter;
    AppendNumber(out, coordinates[i]);
  }
  out += '\n';
}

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

std::string SystemError(const std::string& path, const char* what)
{
  return path + ": " + what + ": " + std::strerror(errno);
}

constexpr std::size_t FlushSize = 1 << 20;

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
  AppendHeader(out, table, delimiter);
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    AppendRow(out, table.Times[p], table.Positions.data() + p * count, count, delimiter);
  }
  return out;
}

struct TableFileWriter::Internals
{
  std::string Path;
  std::string Temporary;
  int Descriptor = -1;
  char Delimiter = '\t';
  std::string Buffer;

  [[noreturn]] void Fail(const char* what)
  {
    const std::string message = SystemError(this->Path, what);
    this->Abandon();
    throw Error(message);
  }

  void Abandon()
  {
    if (this->Descriptor >= 0)
    {
      ::close(this->Descriptor);
      this->Descriptor = -1;
    }
    if (!this->Temporary.empty())
    {
      ::unlink(this->Temporary.c_str());
      this->Temporary.clear();
    }
  }

  void WriteAll(const char* data, std::size_t left)
  {
    if (this->Descriptor < 0)
    {
      throw Error(this->Path + ": the file was already committed or abandoned");
    }
    while (left > 0)
    {
      const ssize_t written = ::write(this->Descriptor, data, left);
      if (written < 0)
      {
        if (errno == EINTR)
        {
          continue;
        }
        this->Fail("write failed");
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
  }

  void Flush()
  {
    this->WriteAll(this->Buffer.data(), this->Buffer.size());
    this->Buffer.clear();
  }

  void FlushIfFull()
  {
    if (this->Buffer.size() >= FlushSize)
    {
      this->Flush();
    }
  }
};

TableFileWriter::TableFileWriter(const std::string& path)
  : Internal(new Internals)
{
  Internals& in = *this->Internal;
  in.Path = path;
  struct stat info;
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
  {
    throw Error(path + ": is a directory, cannot write a table there");
  }
  in.Temporary = path + ".tmp-XXXXXX";
  in.Descriptor = ::mkstemp(in.Temporary.data());
  if (in.Descriptor < 0)
  {
    in.Temporary.clear();
    throw Error(SystemError(path, "cannot create a file in its directory"));
  }
  in.Buffer.reserve(FlushSize + (1 << 16));
}

TableFileWriter::~TableFileWriter()
{
  this->Internal->Abandon();
}

void TableFileWriter::WriteHeader(const JointTable& description, char delimiter)
{
  this->Internal->Delimiter = delimiter;
  AppendHeader(this->Internal->Buffer, description, delimiter);
  this->Internal->FlushIfFull();
}

void TableFileWriter::WriteRow(double time, const double* coordinates, std::size_t count)
{
  AppendRow(this->Internal->Buffer, time, coordinates, count, this->Internal->Delimiter);
  this->Internal->FlushIfFull();
}

void TableFileWriter::WriteText(const std::string& text)
{
  if (text.size() < FlushSize)
  {
    this->Internal->Buffer += text;
    this->Internal->FlushIfFull();
    return;
  }
  this->Internal->Flush(); // large text goes straight to the file, not through a copy
  this->Internal->WriteAll(text.data(), text.size());
}

void TableFileWriter::Commit()
{
  Internals& in = *this->Internal;
  in.Flush();
  // mkstemp creates 0600; give the result the permissions an ordinary new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(in.Descriptor, 0666 & ~mask) != 0)
  {
    in.Fail("cannot set permissions");
  }
  if (::fsync(in.Descriptor) != 0)
  {
    in.Fail("cannot flush to disk");
  }
  const int descriptor = in.Descriptor;
  in.Descriptor = -1;
  if (::close(descriptor) != 0)
  {
    in.Fail("cannot close");
  }
  if (std::rename(in.Temporary.c_str(), in.Path.c_str()) != 0)
  {
    in.Fail("cannot replace");
  }
  in.Temporary.clear();
}

void WriteJointTableFile(const std::string& path, const JointTable& table)
{
  TableFileWriter writer(path);
  writer.WriteHeader(table, DelimiterForPath(path));
  const std::size_t count = 3 * table.Joints();
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    writer.WriteRow(table.Times[p], table.Positions.data() + p * count, count);
  }
  writer.Commit();
}

void WriteFileAtomically(const std::string& path, const std::string& content)
{
  TableFileWriter writer(path);
  writer.WriteText(content);
  writer.Commit();
}

} // namespace jitter
