// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the writers' numbers (ShortestNumber.h): every 8 bytes of the input
// are a double, whose text must be byte for byte what std::to_chars writes without a
// format (from both versions of it), and must read back as the same double.
#include "ShortestNumber.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  for (std::size_t at = 0; at + sizeof(double) <= size; at += sizeof(double))
  {
    double value = 0.0;
    std::memcpy(&value, data + at, sizeof value);
    char expected[64];
    char actual[jitter::ShortestNumberRoom];
    char portable[jitter::ShortestNumberRoom];
    const char* const expectedEnd = std::to_chars(expected, expected + sizeof expected, value).ptr;
    const char* const actualEnd = jitter::WriteShortest(actual, value);
    const char* const portableEnd = jitter::WriteShortestWithWords(portable, value);
    const auto length = static_cast<std::size_t>(actualEnd - actual);
    const auto expectedLength = static_cast<std::size_t>(expectedEnd - expected);
    if (length != expectedLength || std::memcmp(actual, expected, length) != 0 ||
        static_cast<std::size_t>(portableEnd - portable) != expectedLength ||
        std::memcmp(portable, expected, expectedLength) != 0)
    {
      std::fprintf(stderr, "to_chars gives %.*s, WriteShortest %.*s, WriteShortestWithWords %.*s\n",
        static_cast<int>(expectedLength), expected, static_cast<int>(length), actual,
        static_cast<int>(portableEnd - portable), portable);
      std::abort();
    }
    if (std::isfinite(value))
    {
      double back = 0.0;
      std::from_chars(actual, actualEnd, back);
      if (std::memcmp(&back, &value, sizeof value) != 0)
      {
        std::fprintf(stderr, "%.*s does not read back\n", static_cast<int>(length), actual);
        std::abort();
      }
    }
  }
  return 0;
}
