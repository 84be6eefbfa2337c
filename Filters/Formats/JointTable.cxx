// SPDX-License-Identifier: BSD-3-Clause
#include "JointTable.h"

#include <cctype>

namespace jitter
{

bool IsLengthUnitKey(const std::string& key)
{
  std::string normalized;
  for (const char c : key)
  {
    if (std::isalnum(static_cast<unsigned char>(c)))
    {
      normalized += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return normalized == "lengthunit" || normalized == "unit" || normalized == "units";
}

} // namespace jitter
