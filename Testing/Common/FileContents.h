// SPDX-License-Identifier: BSD-3-Clause
// A file's bytes, whole, for tests that make files and compare what was written.
#ifndef FileContents_h
#define FileContents_h

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace jitter_testing
{

inline std::string ReadFileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error("cannot open " + path);
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteFileBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out)
  {
    throw std::runtime_error("cannot write " + path);
  }
}

} // namespace jitter_testing

#endif
