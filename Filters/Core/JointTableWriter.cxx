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

bool EndsWith(const std::string& text, const std::string& suffix)
{
  if (text.size() < suffix.size())
  {
    return false;
  }
  return std::equal(suffix.rbegin(),
    suffix.rend(),
    text.rbegin(),
    [](char wanted, char actual)
    { return std::tolower(static_cast<unsigned char>(actual)) == wanted; });
}

std::string SystemError(const std::string& path, const char* what)
{
  return path + ": " + what + ": " + std::strerror(errno);
}

} // namespace

char DelimiterForPath(const std::string& path)
{
  return EndsWith(path, ".csv") ? ',' : '\t';
}

std::string FormatJointTable(const JointTable& table, char delimiter)
{
  const std::size_t joints = table.Joints();
  std::string out;
  out.reserve(64 + table.Poses() * (1 + 3 * joints) * 22);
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
  const double* position = table.Positions.data();
  for (std::size_t p = 0; p < table.Poses(); ++p)
  {
    AppendNumber(out, table.Times[p]);
    for (std::size_t i = 0; i < 3 * joints; ++i)
    {
      out += delimiter;
      AppendNumber(out, *position++);
    }
    out += '\n';
  }
  return out;
}

void WriteFileAtomically(const std::string& path, const std::string& content)
{
  struct stat info;
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
  {
    throw Error(path + ": is a directory, cannot write a table there");
  }
  std::string temporary = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0)
  {
    throw Error(SystemError(path, "cannot create a file in its directory"));
  }
  auto fail = [&](const char* what)
  {
    const std::string message = SystemError(path, what);
    ::close(fd);
    ::unlink(temporary.c_str());
    throw Error(message);
  };
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0)
  {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      fail("write failed");
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  // mkstemp creates 0600; give the result the permissions an ordinary new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0)
  {
    fail("cannot set permissions");
  }
  if (::fsync(fd) != 0)
  {
    fail("cannot flush to disk");
  }
  if (::close(fd) != 0)
  {
    const std::string message = SystemError(path, "cannot close");
    ::unlink(temporary.c_str());
    throw Error(message);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const std::string message = SystemError(path, "cannot replace");
    ::unlink(temporary.c_str());
    throw Error(message);
  }
}

} // namespace jitter
