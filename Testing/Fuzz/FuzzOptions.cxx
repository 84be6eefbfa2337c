// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for jitter-correct's command line: NUL-separated arguments must parse
// or be refused with a message, never crash.
#include "JitterCorrectOptions.h"

#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<std::string> arguments(1);
  for (std::size_t i = 0; i < size; ++i)
  {
    if (data[i] == 0)
    {
      arguments.emplace_back();
    }
    else
    {
      arguments.back() += static_cast<char>(data[i]);
    }
  }
  JitterCorrectOptions options;
  const std::string why = ParseJitterCorrectOptions(arguments, options);
  if (!why.empty() && why.find("(see --help)") == std::string::npos &&
      why.find("needs a value") == std::string::npos && why.find("expects") == std::string::npos)
  {
    __builtin_trap(); // every refusal says which option, or points to --help
  }
  return 0;
}
