// SPDX-License-Identifier: BSD-3-Clause
// The encodings recordings come in besides UTF-8: Kinect's exporters write UTF-16LE without
// a byte-order mark, and older Windows tools write their ANSI code page. The parsers work on
// UTF-8, so such files are turned into UTF-8 once, on reading.
#ifndef JitterTextEncoding_h
#define JitterTextEncoding_h

#include <cstdint>
#include <string>
#include <string_view>

namespace jitter
{
namespace detail
{

enum class Encoding
{
  Utf8,
  Utf16LittleEndian,
  Utf16BigEndian,
  Windows1252,
};

// The encoding of text starting with `head`: a byte-order mark says it; else UTF-16 is told by
// the zero bytes every ASCII character has in it, UTF-8 by being valid UTF-8, and anything else
// is taken as Windows-1252 (what the reference toolbox's encoding detection finds in such files).
Encoding DetectEncoding(std::string_view head);

// `bytes` as UTF-8 text, without a byte-order mark. Throws jitter::Error naming `source` for
// UTF-16 with an odd number of bytes or a broken surrogate pair.
std::string ToUtf8(std::string_view bytes, const std::string& source);

// The same in place, without a copy when the text is UTF-8 already.
void MakeUtf8(std::string& bytes, const std::string& source);

// Appends the UTF-8 form of the character `code` (at most U+10FFFF).
void AppendUtf8(std::string& out, std::uint32_t code);

} // namespace detail
} // namespace jitter

#endif
