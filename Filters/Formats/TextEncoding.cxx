// SPDX-License-Identifier: BSD-3-Clause
#include "TextEncoding.h"

#include "JitterError.h"

#include <cstdint>

namespace jitter
{
namespace detail
{
namespace
{

bool ValidUtf8(std::string_view text)
{
  std::size_t i = 0;
  while (i < text.size())
  {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    if (byte >= 0xF0 && byte <= 0xF4)
    {
      length = 4;
    }
    else if (byte >= 0xE0)
    {
      length = 3;
    }
    else if (byte >= 0xC2 && byte < 0xE0)
    {
      length = 2;
    }
    else if (byte >= 0x80)
    {
      return false;
    }
    if (i + length > text.size())
    {
      // A sequence cut by the end of a head is not a reason to doubt the file.
      return true;
    }
    for (std::size_t k = 1; k < length; ++k)
    {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80)
      {
        return false;
      }
    }
    i += length;
  }
  return true;
}

// Windows-1252's characters 0x80-0x9F; the rest of its upper half is Latin-1.
const std::uint16_t Windows1252High[32] = { 0x20AC, 0xFFFD, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020,
  0x2021, 0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0xFFFD, 0x017D, 0xFFFD, 0xFFFD, 0x2018, 0x2019,
  0x201C, 0x201D, 0x2022, 0x2013, 0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0xFFFD, 0x017E,
  0x0178 };

std::string FromUtf16(std::string_view bytes, bool little, const std::string& source)
{
  if (bytes.size() % 2 != 0)
  {
    throw Error(source + ": UTF-16 text with an odd number of bytes (" +
                std::to_string(bytes.size()) + "): the file is cut short");
  }
  std::string out;
  out.reserve(bytes.size() / 2 + 16);
  auto unit = [&](std::size_t i)
  {
    const auto a = static_cast<unsigned char>(bytes[i]);
    const auto b = static_cast<unsigned char>(bytes[i + 1]);
    return static_cast<std::uint32_t>(little ? (a | (b << 8)) : ((a << 8) | b));
  };
  for (std::size_t i = 0; i < bytes.size(); i += 2)
  {
    std::uint32_t code = unit(i);
    if (code >= 0xD800 && code < 0xDC00)
    {
      const std::uint32_t low = i + 3 < bytes.size() ? unit(i + 2) : 0;
      if (low < 0xDC00 || low >= 0xE000)
      {
        throw Error(source + ": byte " + std::to_string(i) +
                    ": broken UTF-16 (a high surrogate without its low half)");
      }
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
      i += 2;
    }
    else if (code >= 0xDC00 && code < 0xE000)
    {
      throw Error(
        source + ": byte " + std::to_string(i) + ": broken UTF-16 (a lone low surrogate)");
    }
    AppendUtf8(out, code);
  }
  return out;
}

} // namespace

void AppendUtf8(std::string& out, std::uint32_t code)
{
  if (code < 0x80)
  {
    out += static_cast<char>(code);
  }
  else if (code < 0x800)
  {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
  else if (code < 0x10000)
  {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
  else
  {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

Encoding DetectEncoding(std::string_view head)
{
  auto at = [&](std::size_t i)
  { return i < head.size() ? static_cast<unsigned char>(head[i]) : 0x100; };
  if (at(0) == 0xFF && at(1) == 0xFE)
  {
    return Encoding::Utf16LittleEndian;
  }
  if (at(0) == 0xFE && at(1) == 0xFF)
  {
    return Encoding::Utf16BigEndian;
  }
  if (at(0) == 0xEF && at(1) == 0xBB && at(2) == 0xBF)
  {
    return Encoding::Utf8;
  }
  if (head.size() >= 2 && at(0) != 0 && at(1) == 0)
  {
    return Encoding::Utf16LittleEndian;
  }
  if (head.size() >= 2 && at(0) == 0 && at(1) != 0)
  {
    return Encoding::Utf16BigEndian;
  }
  return ValidUtf8(head) ? Encoding::Utf8 : Encoding::Windows1252;
}

std::string ToUtf8(std::string_view bytes, const std::string& source)
{
  std::string text(bytes);
  MakeUtf8(text, source);
  return text;
}

void MakeUtf8(std::string& bytes, const std::string& source)
{
  const Encoding encoding = DetectEncoding(std::string_view(bytes).substr(0, 1 << 16));
  const std::string_view view(bytes);
  switch (encoding)
  {
    case Encoding::Utf8:
      if (view.substr(0, 3) == "\xEF\xBB\xBF")
      {
        bytes.erase(0, 3);
      }
      return;
    case Encoding::Utf16LittleEndian:
    case Encoding::Utf16BigEndian:
    {
      const bool mark = (view.substr(0, 2) == "\xFF\xFE") || (view.substr(0, 2) == "\xFE\xFF");
      bytes = FromUtf16(view.substr(mark ? 2 : 0), encoding == Encoding::Utf16LittleEndian, source);
      return;
    }
    case Encoding::Windows1252:
    {
      std::string out;
      out.reserve(bytes.size() + bytes.size() / 8);
      for (char c : bytes)
      {
        const auto byte = static_cast<unsigned char>(c);
        AppendUtf8(out, byte < 0x80 ? byte : (byte < 0xA0 ? Windows1252High[byte - 0x80] : byte));
      }
      bytes = std::move(out);
      return;
    }
  }
}

} // namespace detail
} // namespace jitter
