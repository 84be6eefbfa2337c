// SPDX-License-Identifier: BSD-3-Clause
#include "ShortestNumber.h"

// Header-only (fmt::fmt-header-only): the digits' routine is compiled here, and the programs
// load no library for it.
#ifndef FMT_HEADER_ONLY
#define FMT_HEADER_ONLY 1
#endif
#include <fmt/format.h>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "digits are stored as words");
static_assert(FMT_VERSION >= 90000 && FMT_VERSION < 110000,
  "fmt::detail::dragonbox::to_decimal as fmt 9 and 10 have it");

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>

// The shuffles' version is chosen when the program starts, on x86-64 processors that
// have SSSE3 (all but the oldest).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define JITTER_SHORTEST_WITH_SHUFFLES 1
#include <tmmintrin.h>
#else
#define JITTER_SHORTEST_WITH_SHUFFLES 0
#endif

namespace jitter
{

namespace
{

constexpr char TwoDigits[] = "00010203040506070809"
                             "10111213141516171819"
                             "20212223242526272829"
                             "30313233343536373839"
                             "40414243444546474849"
                             "50515253545556575859"
                             "60616263646566676869"
                             "70717273747576777879"
                             "80818283848586878889"
                             "90919293949596979899";

constexpr std::uint64_t PowersOfTen[] = { 1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull,
  1000000ull, 10000000ull, 100000000ull, 1000000000ull, 10000000000ull, 100000000000ull,
  1000000000000ull, 10000000000000ull, 100000000000000ull, 1000000000000000ull,
  10000000000000000ull, 100000000000000000ull, 1000000000000000000ull };

// How many decimal digits v has (v < 10^18: a double's significand has at most 17).
int DigitCount(std::uint64_t v)
{
  // log10(2) ~ 1233 / 4096 gives the count or one less.
  const int bits = 64 - __builtin_clzll(v | 1);
  const int guess = (bits * 1233) >> 12;
  return guess + (v >= PowersOfTen[guess] ? 1 : 0);
}

// The 8 digits of v < 10^8 as the bytes of a word, the first digit in the lowest byte,
// computed in the register: digits stored a byte or two at a time and read back as words
// would stall the processor on every number.
std::uint64_t EightDigitWord(std::uint32_t v)
{
  // Lanes of 32 bits hold the two halves of 4 digits, then lanes of 16 bits hold pairs,
  // then bytes hold digits. A quotient by 100 of a value below 10^4 is (x * 10486) >> 20,
  // by 10 of one below 100 is (x * 103) >> 10; what spills into the lane below is masked.
  std::uint64_t x = (v / 10000) | (static_cast<std::uint64_t>(v % 10000) << 32);
  std::uint64_t q = ((x * 10486) >> 20) & 0x0000007F0000007Full;
  x = q | ((x - q * 100) << 16);
  q = ((x * 103) >> 10) & 0x000F000F000F000Full;
  x = q | ((x - q * 10) << 8);
  return x + 0x3030303030303030ull;
}

void Store(char* at, std::uint64_t word)
{
  std::memcpy(at, &word, sizeof word); // the lowest byte first, on a little-endian machine
}

// "e+05", "e-308": the exponent of a scientific text.
char* WriteExponent(char* at, int exponent)
{
  at[0] = 'e';
  at[1] = exponent < 0 ? '-' : '+';
  at += 2;
  int magnitude = exponent < 0 ? -exponent : exponent;
  if (magnitude >= 100)
  {
    *at++ = static_cast<char>('0' + magnitude / 100);
    magnitude %= 100;
  }
  std::memcpy(at, TwoDigits + 2 * magnitude, 2);
  return at + 2;
}

// value = Significand x 10^Exponent, the significand as short as reading back allows, of
// Digits digits.
struct ShortestDecimal
{
  std::uint64_t Significand = 0;
  int Exponent = 0;
  int Digits = 0;
};

// What both versions do first. Writes the sign (without a branch: half the numbers of a
// recording are negative, at random) and moves `at` past it; then the whole text of the
// values that have no digits to make, infinities and NaNs ("inf", "-nan", ... as to_chars
// spells them) and zeros, and returns its end. For every other value, its digits, and null.
inline char* StartNumber(char*& at, double value, ShortestDecimal& decimal) noexcept
{
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  constexpr std::uint64_t ExponentBits = 0x7ff0000000000000ull;
  if ((bits & ExponentBits) == ExponentBits)
  {
    return std::to_chars(at, at + LongestShortestNumber, value).ptr;
  }
  *at = '-';
  at += bits >> 63;
  if ((bits << 1) == 0)
  {
    *at = '0';
    return at + 1;
  }
  const auto shortest = fmt::detail::dragonbox::to_decimal(value);
  decimal.Significand = shortest.significand;
  decimal.Exponent = shortest.exponent;
  decimal.Digits = DigitCount(decimal.Significand);
  return nullptr;
}

} // namespace

char* WriteShortestWithWords(char* at, double value) noexcept
{
  char* const start = at;
  ShortestDecimal decimal;
  if (char* const end = StartNumber(at, value, decimal))
  {
    return end;
  }
  const auto [significand, exponent, digits] = decimal;
  const int scientificExponent = exponent + digits - 1;
  const int magnitude = scientificExponent < 0 ? -scientificExponent : scientificExponent;
  // d.ddde+XX, or one digit without the point.
  const int scientificLength = digits + (digits > 1 ? 1 : 0) + 2 + (magnitude >= 100 ? 3 : 2);
  const int fixedLength = exponent >= 0 ? digits + exponent
                          : -exponent < digits
                            ? digits + 1
                            : 2 - exponent; // "0." and the zeros before the digits
  if (fixedLength <= scientificLength && exponent > 0)
  {
    // An integer written with zeros after its significant digits: to_chars writes the
    // double's exact decimal value there (above 2^53 the two differ), so it has the last word.
    return std::to_chars(start, start + LongestShortestNumber, value).ptr;
  }
  // The digits, the first one leading whatever their count: one digit, then two words of
  // eight (what follows the last digit is zeros, overwritten by the text after it or by the
  // next number). Every piece is stored whole at its place; the decimal point is put in by
  // storing the digits after it once more, a byte further on.
  const std::uint64_t leading = significand * PowersOfTen[17 - digits];
  const auto first = static_cast<char>('0' + leading / 10000000000000000ull);
  const std::uint64_t rest = leading % 10000000000000000ull;
  const std::uint64_t high = EightDigitWord(static_cast<std::uint32_t>(rest / 100000000u));
  const std::uint64_t low = EightDigitWord(static_cast<std::uint32_t>(rest % 100000000u));
  if (fixedLength <= scientificLength)
  {
    const int point = digits + exponent; // digits before the point; none when <= 0
    if (exponent == 0 || point > 8)
    {
      // Integers, and numbers of more than 8 digits before the point: rare, branched.
      at[0] = first;
      Store(at + 1, high);
      Store(at + 9, low);
      if (exponent == 0)
      {
        return at + digits;
      }
      Store(at + point + 1, low >> (8 * (point - 9)));
      at[point] = '.';
      return at + digits + 1;
    }
    // Below 1 ("0.", 0-3 zeros, the digits: a longer text would lose to the scientific
    // one) or with 1-8 digits before the point. Which of the two comes at random in a
    // recording, so both are written by the same stores, their places and words chosen
    // without a branch.
    const bool belowOne = point <= 0;
    std::memcpy(at, "0.000000", 8);
    char* const digitsAt = belowOne ? at + 2 - point : at;
    digitsAt[0] = first;
    Store(digitsAt + 1, high);
    Store(digitsAt + 9, low);
    // Above 1, the digits after the point once more a byte further on, then the point;
    // below 1, the same words again where they are, and the point where it is.
    const int shift = belowOne ? 0 : 8 * (point - 1);
    Store(belowOne ? digitsAt + 1 : at + point + 1, high >> shift);
    Store(belowOne ? digitsAt + 9 : at + 10, low);
    at[belowOne ? 1 : point] = '.';
    return belowOne ? digitsAt + digits : at + digits + 1;
  }
  at[0] = first;
  at[1] = '.';
  Store(at + 2, high);
  Store(at + 10, low);
  at += digits > 1 ? digits + 1 : 1;
  return WriteExponent(at, scientificExponent);
}

#if JITTER_SHORTEST_WITH_SHUFFLES
namespace
{

// The 16 digits of high * 10^8 + low (both below 10^8), leading zeros included, a byte
// each, the first in the lowest byte: the four groups of four digits are divided at once in
// 16- and 32-bit lanes, by products with rounded-up reciprocals.
__attribute__((target("ssse3"))) __m128i SixteenDigits(std::uint32_t high, std::uint32_t low)
{
  __m128i x = _mm_set_epi64x(low, high);
  // 32-bit lanes, the 4 digits above then the 4 below: x / 10^4 = (x * 3518437209) >> 45.
  const __m128i fours = _mm_srli_epi64(_mm_mul_epu32(x, _mm_set1_epi32(-776530087)), 45);
  x = _mm_or_si128(
    fours, _mm_slli_epi64(_mm_sub_epi32(x, _mm_mul_epu32(fours, _mm_set1_epi32(10000))), 32));
  // 16-bit lanes, 2 digits and 2: y / 100 = (y * 5243) >> 19 below 10^4.
  const __m128i twos = _mm_srli_epi16(_mm_mulhi_epu16(x, _mm_set1_epi32(5243)), 3);
  x = _mm_or_si128(
    twos, _mm_slli_epi32(_mm_sub_epi16(x, _mm_mullo_epi16(twos, _mm_set1_epi32(100))), 16));
  // Bytes, a digit and a digit: z / 10 = (z * 6554) >> 16 below 100.
  const __m128i ones = _mm_mulhi_epu16(x, _mm_set1_epi16(6554));
  x = _mm_or_si128(
    ones, _mm_slli_epi16(_mm_sub_epi16(x, _mm_mullo_epi16(ones, _mm_set1_epi16(10))), 8));
  return _mm_add_epi8(x, _mm_set1_epi8('0'));
}

// With p digits before the point (1 to 16), where the 16 digits after the first one go:
// the first p - 1, the point, then the others, the last one falling off (it is stored
// apart). p = 0: the digits as they are.
struct PointLayouts
{
  alignas(16) std::uint8_t Shuffle[17][16];
  alignas(16) char Point[17][16];

  constexpr PointLayouts()
    : Shuffle()
    , Point()
  {
    for (int p = 0; p <= 16; ++p)
    {
      for (int i = 0; i < 16; ++i)
      {
        const bool point = p > 0 && i == p - 1;
        const bool before = p == 0 || i < p - 1;
        Shuffle[p][i] = point ? 0x80 : static_cast<std::uint8_t>(before ? i : i - 1);
        Point[p][i] = point ? '.' : '\0';
      }
    }
  }
};
constexpr PointLayouts Layouts;

__m128i Load(const void* at)
{
  return _mm_load_si128(static_cast<const __m128i*>(at));
}

void Store(char* at, __m128i bytes)
{
  _mm_storeu_si128(reinterpret_cast<__m128i*>(at), bytes);
}

// What WriteShortestWithWords writes, the 16 digits after the first made in vector lanes and
// the point put among them by one byte shuffle (SSSE3): a quarter less time a number.
__attribute__((target("ssse3"))) char* WriteShortestWithShuffles(char* at, double value) noexcept
{
  char* const start = at;
  ShortestDecimal decimal;
  if (char* const end = StartNumber(at, value, decimal))
  {
    return end;
  }
  const auto [significand, exponent, digits] = decimal;
  // 17 digits, the first not zero, zeros after the number's own.
  const std::uint64_t leading = significand * PowersOfTen[17 - digits];
  const std::uint64_t aboveEight = leading / 100000000u;
  const auto firstDigit = static_cast<std::uint32_t>(aboveEight) / 100000000u;
  const __m128i sixteen =
    SixteenDigits(static_cast<std::uint32_t>(aboveEight) - firstDigit * 100000000u,
      static_cast<std::uint32_t>(leading - aboveEight * 100000000u));
  const char first = static_cast<char>('0' + firstDigit);
  const int point = digits + exponent; // digits before the point; none when <= 0
  if (exponent < 0 && point >= -2)
  {
    // Fixed and shorter than scientific, as a recording's numbers nearly all are: digits
    // after the point, at most two zeros before them. Below 1 or above comes at random in
    // a recording, so both are written by the same stores.
    const bool belowOne = point <= 0;
    const int layout = belowOne ? 0 : point;
    const __m128i laidOut = _mm_or_si128(
      _mm_shuffle_epi8(sixteen, Load(Layouts.Shuffle[layout])), Load(Layouts.Point[layout]));
    std::memcpy(at, "0.000000", 8);
    char* const digitsAt = belowOne ? at + 2 - point : at;
    // Above 1 this is the 17th digit, after the point; below 1 the digits overwrite it.
    at[17] = static_cast<char>(_mm_extract_epi16(sixteen, 7) >> 8);
    digitsAt[0] = first;
    Store(digitsAt + 1, laidOut);
    return belowOne ? digitsAt + digits : at + digits + 1;
  }
  const int scientificExponent = point - 1;
  const int magnitude = scientificExponent < 0 ? -scientificExponent : scientificExponent;
  const int scientificLength = digits + (digits > 1 ? 1 : 0) + 2 + (magnitude >= 100 ? 3 : 2);
  const int fixedLength = exponent >= 0 ? digits + exponent : 2 - exponent;
  if (fixedLength <= scientificLength)
  {
    if (exponent > 0)
    {
      // As in WriteShortestWithWords: to_chars has the last word on such integers.
      return std::to_chars(start, start + LongestShortestNumber, value).ptr;
    }
    if (exponent < 0)
    {
      // "0.000" and the digits: as long as the scientific text, which loses the tie.
      std::memcpy(at, "0.000", 5);
      at[5] = first;
      Store(at + 6, sixteen);
      return at + 5 + digits;
    }
    at[0] = first;
    Store(at + 1, sixteen);
    return at + digits;
  }
  at[0] = first;
  at[1] = '.';
  Store(at + 2, sixteen);
  at += digits > 1 ? digits + 1 : 1;
  return WriteExponent(at, scientificExponent);
}

bool ProcessorShuffles()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("ssse3");
}

const bool WithShuffles = ProcessorShuffles();

} // namespace
#endif

bool ShortestNumberUsesShuffles() noexcept
{
#if JITTER_SHORTEST_WITH_SHUFFLES
  return WithShuffles;
#else
  return false;
#endif
}

char* WriteShortest(char* at, double value) noexcept
{
#if JITTER_SHORTEST_WITH_SHUFFLES
  if (WithShuffles)
  {
    return WriteShortestWithShuffles(at, value);
  }
#endif
  return WriteShortestWithWords(at, value);
}

} // namespace jitter
