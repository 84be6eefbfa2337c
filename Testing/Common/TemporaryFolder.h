// SPDX-License-Identifier: BSD-3-Clause
// A fresh folder under /tmp for one test, removed with everything in it afterwards.
#ifndef TemporaryFolder_h
#define TemporaryFolder_h

#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace jitter_testing
{

class TemporaryFolder
{
public:
  TemporaryFolder()
  {
    std::string pattern = "/tmp/jitter-test-XXXXXX";
    if (!::mkdtemp(pattern.data()))
    {
      throw std::runtime_error("cannot make a temporary folder");
    }
    this->Path = pattern;
  }
  ~TemporaryFolder()
  {
    std::error_code ignored;
    std::filesystem::remove_all(this->Path, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  std::string File(const std::string& name) const { return this->Path + "/" + name; }
  // How many entries the folder holds: what a failed write must not leave behind.
  std::size_t Entries() const
  {
    std::size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(this->Path))
    {
      (void)entry;
      ++count;
    }
    return count;
  }

  std::string Path;
};

} // namespace jitter_testing

#endif
