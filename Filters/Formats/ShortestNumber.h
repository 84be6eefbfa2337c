// SPDX-License-Identifier: BSD-3-Clause
// The text every writer gives a double: the shortest that reads back as the same value,
// byte for byte what std::to_chars(first, last, value) writes without a format (fixed or
// scientific, whichever is shorter, fixed on a tie). Writing numbers is most of what writing
// a recording costs; libstdc++'s to_chars takes twice the time of the digits alone, so the
// digits come from Dragonbox (Debian's libfmt) and the layout is written here, a few
// fixed-size copies a number.
#ifndef JitterShortestNumber_h
#define JitterShortestNumber_h

#include <cstddef>

namespace jitter
{

// The bytes WriteShortest may touch after `at`: the text itself is at most 24 bytes
// ("-2.2250738585072014e-308"); the rest is scratch that later text overwrites.
constexpr std::size_t ShortestNumberRoom = 48;

// The longest text WriteShortest returns.
constexpr std::size_t LongestShortestNumber = 24;

// Writes the shortest round-trip text of `value` at `at`, which has ShortestNumberRoom
// bytes of room, and returns where it ends.
char* WriteShortest(char* at, double value) noexcept;

// WriteShortest as any processor runs it, digits made in 64-bit words. WriteShortest itself
// makes them in vector lanes where the processor shuffles bytes (x86-64 with SSSE3), which
// takes a quarter less time; both write the same bytes.
char* WriteShortestWithWords(char* at, double value) noexcept;

// Whether WriteShortest uses the vector lanes on this processor.
bool ShortestNumberUsesShuffles() noexcept;

} // namespace jitter

#endif
