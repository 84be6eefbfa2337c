// SPDX-License-Identifier: BSD-3-Clause
#include "JointParametersFile.h"

#include "JitterError.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace
{

std::string Trimmed(const std::string& cell)
{
  const std::size_t first = cell.find_first_not_of(" \t\r");
  if (first == std::string::npos)
  {
    return std::string();
  }
  const std::size_t last = cell.find_last_not_of(" \t\r");
  return cell.substr(first, last - first + 1);
}

std::vector<std::string> Cells(const std::string& line, char separator)
{
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true)
  {
    const std::size_t end = line.find(separator, start);
    cells.push_back(
      Trimmed(line.substr(start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos)
    {
      return cells;
    }
    start = end + 1;
  }
}

std::string Lower(std::string text)
{
  for (char& c : text)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return text;
}

bool IsNumber(const std::string& text)
{
  const char* start = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(start, &end);
  return end != start && *end == '\0' && errno != ERANGE && std::isfinite(value);
}

} // namespace

std::vector<std::vector<std::string>> ParseJointParameters(
  const std::string& text, const std::string& name)
{
  std::istringstream lines(text);
  std::string line;
  std::size_t number = 0;
  auto fail = [&](const std::string& what)
  { throw jitter::Error(name + ": line " + std::to_string(number) + ": " + what); };
  char separator = '\t';
  int columns[3] = { -1, -1, -1 }; // Joint, VelocityThreshold, Window
  std::size_t width = 0;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line))
  {
    ++number;
    if (Trimmed(line).empty())
    {
      continue;
    }
    if (width == 0)
    {
      separator = line.find('\t') != std::string::npos ? '\t' : ',';
      const std::vector<std::string> header = Cells(line, separator);
      static const char* const names[3] = { "joint", "velocitythreshold", "window" };
      for (std::size_t c = 0; c < header.size(); ++c)
      {
        const std::string key = Lower(header[c]);
        for (int k = 0; k < 3; ++k)
        {
          if (key == names[k])
          {
            columns[k] = static_cast<int>(c);
          }
        }
      }
      if (columns[0] < 0 || (columns[1] < 0 && columns[2] < 0))
      {
        fail("expected a header with the columns Joint, VelocityThreshold and Window, found '" +
             Trimmed(line) + "'");
      }
      width = header.size();
      continue;
    }
    const std::vector<std::string> cells = Cells(line, separator);
    if (cells.size() != width)
    {
      fail("expected " + std::to_string(width) + " cells, as in the header, found " +
           std::to_string(cells.size()));
    }
    std::vector<std::string> row(3);
    for (int k = 0; k < 3; ++k)
    {
      row[static_cast<std::size_t>(k)] =
        columns[k] < 0 ? std::string() : cells[static_cast<std::size_t>(columns[k])];
    }
    if (row[0].empty())
    {
      fail("the joint name is empty");
    }
    for (int k = 1; k < 3; ++k)
    {
      if (!row[static_cast<std::size_t>(k)].empty() && !IsNumber(row[static_cast<std::size_t>(k)]))
      {
        fail(std::string(k == 1 ? "VelocityThreshold" : "Window") + " of '" + row[0] + "': '" +
             row[static_cast<std::size_t>(k)] + "' is not a number");
      }
    }
    rows.push_back(std::move(row));
  }
  if (width == 0)
  {
    throw jitter::Error(name + ": the file is empty: expected a header with the columns Joint, "
                               "VelocityThreshold and Window");
  }
  return rows;
}

std::vector<std::vector<std::string>> ReadJointParametersFile(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    throw jitter::Error(path + ": cannot open: " + std::strerror(errno));
  }
  std::ostringstream text;
  text << file.rdbuf();
  return ParseJointParameters(text.str(), path);
}
