// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterError_h
#define JitterError_h

#include <stdexcept>
#include <string>

namespace jitter
{

// Every failure of the core is reported as this exception, with a message meant for the
// person who chose the parameters or produced the file: what is wrong, and where.
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& message)
    : std::runtime_error(message)
  {
  }
};

} // namespace jitter

#endif
