// SPDX-License-Identifier: BSD-3-Clause
#include "JointTableParser.h"

#include "FormatParsers.h"
#include "JitterError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sys/stat.h>

namespace jitter
{

namespace
{

JointTable ParseAnyFormat(detail::TableText& text)
{
  if (text.Empty())
  {
    text.Fail(0, "the file is empty");
  }
  // The format is told by the content, not by the file name: each export starts with its
  // own signature.
  const std::string_view first = text.PeekContentLine();
  const std::string key =
    detail::Lower(detail::Trim(first.substr(0, first.find_first_of("\t,")), '\t'));
  if (key == "pathfiletype")
  {
    return detail::ParseTrc(text);
  }
  if (key == "no_of_frames")
  {
    return detail::ParseQualisysTsv(text);
  }
  return detail::ParseWideTable(text);
}

} // namespace

JointTable ParseJointTable(std::string_view content, const std::string& source)
{
  detail::TableText text(content, source);
  return ParseAnyFormat(text);
}

JointTable ReadJointTableFile(const std::string& path)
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
  // Parsed as it is read: the text of a long recording is never held whole.
  detail::TableText text(
    file.get(), S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0, path);
  return ParseAnyFormat(text);
}

} // namespace jitter
