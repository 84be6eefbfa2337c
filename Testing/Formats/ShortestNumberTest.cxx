// SPDX-License-Identifier: BSD-3-Clause
// The writers' numbers (ShortestNumber.h) against the C++ library's own shortest text,
// std::to_chars without a format: byte for byte, on the kinds of values a recording holds
// and on every kind a double can be.
#include "ShortestNumber.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace
{

std::string Library(double value)
{
  char text[64];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

using Writer = char* (*)(char*, double) noexcept;

std::string Written(Writer write, double value)
{
  // Poisoned room, so that a byte the text relies on but never writes shows.
  char text[jitter::ShortestNumberRoom + 8];
  std::memset(text, '#', sizeof text);
  char* const end = write(text, value);
  EXPECT_LE(end - text, static_cast<std::ptrdiff_t>(jitter::LongestShortestNumber));
  return std::string(text, end);
}

// What WriteShortest writes, once the portable version has been found to write the same.
std::string Ours(double value)
{
  const std::string text = Written(jitter::WriteShortest, value);
  EXPECT_EQ(Written(jitter::WriteShortestWithWords, value), text) << "for " << text;
  return text;
}

double FromBits(std::uint64_t bits)
{
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// Counts the values whose texts differ, and shows the first few.
class Mismatches
{
public:
  void Check(double value)
  {
    ++this->Checked;
    const std::string expected = Library(value);
    const std::string actual = Written(jitter::WriteShortest, value);
    const std::string portable = Written(jitter::WriteShortestWithWords, value);
    if ((expected != actual || expected != portable) && ++this->Count <= 5)
    {
      ADD_FAILURE() << "to_chars gives " << expected << ", WriteShortest " << actual
                    << ", WriteShortestWithWords " << portable;
    }
  }
  long Count = 0;
  long Checked = 0;
};

TEST(ShortestNumber, UsesTheVectorLanesWhereTheProcessorHasThem)
{
#if defined(__x86_64__)
  __builtin_cpu_init();
  EXPECT_EQ(jitter::ShortestNumberUsesShuffles(), __builtin_cpu_supports("ssse3") != 0);
#else
  EXPECT_FALSE(jitter::ShortestNumberUsesShuffles());
#endif
}

TEST(ShortestNumber, HandWrittenCasesOfEveryLayout)
{
  EXPECT_EQ(Ours(0.0), "0");
  EXPECT_EQ(Ours(-0.0), "-0");
  EXPECT_EQ(Ours(1.0), "1");
  EXPECT_EQ(Ours(-2.5), "-2.5");
  EXPECT_EQ(Ours(0.1), "0.1");
  EXPECT_EQ(Ours(1.0444834236526488), "1.0444834236526488");
  EXPECT_EQ(Ours(-0.07237191359744942), "-0.07237191359744942");
  EXPECT_EQ(Ours(123456.789), "123456.789");
  EXPECT_EQ(Ours(0.001), "0.001");       // as long as 1e-03: fixed wins the tie
  EXPECT_EQ(Ours(0.0001), "1e-04");      // shorter than 0.0001
  EXPECT_EQ(Ours(0.000123), "0.000123"); // as long as 1.23e-04
  EXPECT_EQ(Ours(1e5), "1e+05");
  EXPECT_EQ(Ours(123000.0), "123000");
  EXPECT_EQ(Ours(1e100), "1e+100");
  EXPECT_EQ(Ours(-1.5e-300), "-1.5e-300");
  EXPECT_EQ(Ours(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(Ours(std::numeric_limits<double>::denorm_min()), "5e-324");
  EXPECT_EQ(Ours(-std::numeric_limits<double>::min()), "-2.2250738585072014e-308");
  EXPECT_EQ(Ours(12345678.25), "12345678.25");   // 8 digits before the point
  EXPECT_EQ(Ours(123456789.25), "123456789.25"); // 9: the rarer layout
  EXPECT_EQ(Ours(1234567890123456.8), "1234567890123456.8");
  EXPECT_EQ(Ours(123456789012345.67), "123456789012345.67");       // 17 digits, 15 before the point
  EXPECT_EQ(Ours(0.0012345678901234567), "0.0012345678901234567"); // two zeros, 17 digits
  EXPECT_EQ(Ours(0.00012345678901234567), "0.00012345678901234567"); // three: fixed on a tie
  EXPECT_EQ(Ours(0.005), "0.005");
  EXPECT_EQ(Ours(-12.0), "-12");
  EXPECT_EQ(Ours(std::ldexp(1.0, 70)), "1180591620717411303424"); // exact, as to_chars
  EXPECT_EQ(Ours(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(Ours(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(Ours(std::numeric_limits<double>::quiet_NaN()),
    Library(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(Ours(-std::numeric_limits<double>::quiet_NaN()),
    Library(-std::numeric_limits<double>::quiet_NaN()));
}

TEST(ShortestNumber, TheSameBytesAsToCharsOnValuesOfEveryKind)
{
  Mismatches mismatches;
  std::mt19937_64 random(20261218);
  std::uniform_int_distribution<std::uint64_t> anyBits;
  std::normal_distribution<double> coordinate(0.0, 1.0);
  std::uniform_int_distribution<int> decade(-30, 30);
  for (int i = 0; i < 400000; ++i)
  {
    const std::uint64_t bits = anyBits(random);
    mismatches.Check(FromBits(bits));                             // any double at all
    mismatches.Check(coordinate(random));                         // coordinates in metres
    mismatches.Check(coordinate(random) * 1000.0);                // in millimetres
    mismatches.Check(std::round(coordinate(random) * 1e4) / 1e4); // rounded by a tracker
    mismatches.Check(static_cast<double>(bits % 1000000) * std::pow(10.0, decade(random)));
    mismatches.Check(static_cast<double>(static_cast<float>(coordinate(random)))); // from floats
    mismatches.Check(i / 120.0); // timestamps at 120 Hz
  }
  // Every power of two and its neighbours: the boundaries of the shortest digits.
  for (int e = -1074; e <= 1023; ++e)
  {
    const double power = std::ldexp(1.0, e);
    for (const double v : { power, std::nextafter(power, 0.0), std::nextafter(power, 2.0 * power) })
    {
      mismatches.Check(v);
      mismatches.Check(-v);
    }
  }
  // Powers of ten times small integers and their neighbours: where fixed and scientific
  // texts change places, and where digits carry.
  for (int e = -325; e <= 308; ++e)
  {
    for (int m = 1; m < 100; m += 7)
    {
      const double v = m * std::pow(10.0, e);
      mismatches.Check(v);
      mismatches.Check(std::nextafter(v, 0.0));
      mismatches.Check(std::nextafter(v, std::numeric_limits<double>::infinity()));
    }
  }
  // Subnormals, the largest integers a double holds exactly, and beyond.
  for (std::uint64_t bits = 1; bits < 5000; ++bits)
  {
    mismatches.Check(FromBits(bits));
  }
  for (std::int64_t i = -100; i < 100; ++i)
  {
    mismatches.Check(static_cast<double>((std::int64_t(1) << 53) + i));
  }
  EXPECT_EQ(mismatches.Count, 0) << "of " << mismatches.Checked << " values";
  EXPECT_GT(mismatches.Checked, 2800000);
}

} // namespace
