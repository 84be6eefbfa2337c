// SPDX-License-Identifier: BSD-3-Clause
// C3D, the biomechanics standard (c3d.org): a 512-byte header block, a parameter section of
// groups and parameters, then the data section: per frame, four words per 3D point (X, Y,
// Z and the residual word) and the frame's analog samples. Read from files of the three
// processor types (Intel, DEC, MIPS), in integer or float storage. Written two ways: over
// the C3D a recording was read from, changing only the samples that differ (everything
// else of the file kept byte for byte), or new, from a recording read from another format
// (Intel, float storage).
#include "AtomicFile.h"
#include "Format.h"
#include "HugePages.h"
#include "JitterError.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <set>
#include <sys/mman.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace jitter
{
namespace
{

constexpr std::size_t BlockSize = 512;
constexpr unsigned char PointKey = 0x50;
enum ProcessorType : int
{
  Intel = 1,
  Dec = 2,
  Mips = 3
};

std::string Hex(unsigned value)
{
  static const char digits[] = "0123456789ABCDEF";
  return std::string("0x") + digits[(value >> 4) & 15] + digits[value & 15];
}

// The content of a C3D: a file read at offsets as needed (a long recording is never held
// whole), or bytes in memory.
class ByteSource
{
public:
  ByteSource(std::string_view memory, std::string name)
    : Memory(memory)
    , Name(std::move(name))
    , Length(memory.size())
  {
  }

  explicit ByteSource(const std::string& path)
    : Name(path)
  {
    this->File = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat info;
    if (this->File < 0 || ::fstat(this->File, &info) != 0)
    {
      const std::string reason = std::strerror(errno);
      this->Close();
      throw Error(path + ": cannot open: " + reason);
    }
    if (!S_ISREG(info.st_mode))
    {
      this->Close();
      throw Error(path + ": is not a regular file (a C3D is read at offsets)");
    }
    this->Length = static_cast<std::uint64_t>(info.st_size);
  }

  ~ByteSource() { this->Close(); }
  ByteSource(const ByteSource&) = delete;
  ByteSource& operator=(const ByteSource&) = delete;

  std::uint64_t Size() const { return this->Length; }
  const std::string& Path() const { return this->Name; }

  // Bytes [offset, offset + size); throws naming `what` when they are past the end.
  void Read(std::uint64_t offset, std::size_t size, unsigned char* to, const char* what) const
  {
    if (offset > this->Length || size > this->Length - offset)
    {
      throw Error(this->Name + ": " + what + " (bytes " + std::to_string(offset) + " to " +
                  std::to_string(offset + size) + ") is past the end of the file (" +
                  std::to_string(this->Length) + " bytes): the file is truncated");
    }
    if (this->File < 0)
    {
      std::memcpy(to, this->Memory.data() + offset, size);
      return;
    }
    while (size > 0)
    {
      const ssize_t got = ::pread(this->File, to, size, static_cast<off_t>(offset));
      if (got <= 0)
      {
        if (got < 0 && errno == EINTR)
        {
          continue;
        }
        throw Error(this->Name + ": cannot read " + what + ": " +
                    (got < 0 ? std::strerror(errno) : "the file became shorter"));
      }
      to += got;
      offset += static_cast<std::uint64_t>(got);
      size -= static_cast<std::size_t>(got);
    }
  }

private:
  void Close()
  {
    if (this->File >= 0)
    {
      ::close(this->File);
      this->File = -1;
    }
  }

  std::string_view Memory;
  std::string Name;
  std::uint64_t Length = 0;
  int File = -1;
};

// Numbers as a processor type stores them: 16-bit words little-endian (Intel, DEC) or
// big-endian (MIPS); 32-bit reals IEEE little-endian (Intel), IEEE big-endian (MIPS) or
// VAX F-floating (DEC: the two 16-bit halves swapped, exponent biased by 128, not 127,
// with the leading bit of the significand after the binary point).
template<int Processor>
struct Numbers
{
  static std::uint16_t Word(const unsigned char* p)
  {
    return Processor == Mips ? static_cast<std::uint16_t>(p[0] << 8 | p[1])
                             : static_cast<std::uint16_t>(p[0] | p[1] << 8);
  }

  static void PutWord(unsigned char* p, std::uint16_t value)
  {
    const auto high = static_cast<unsigned char>(value >> 8);
    const auto low = static_cast<unsigned char>(value & 0xFF);
    p[0] = Processor == Mips ? high : low;
    p[1] = Processor == Mips ? low : high;
  }

  static std::uint32_t Bits(const unsigned char* p)
  {
    if (Processor == Mips)
    {
      return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
             p[3];
    }
    if (Processor == Dec)
    {
      return std::uint32_t(p[1]) << 24 | std::uint32_t(p[0]) << 16 | std::uint32_t(p[3]) << 8 |
             p[2];
    }
    return std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[1]) << 8 | p[0];
  }

  static double Real(const unsigned char* p)
  {
    const std::uint32_t bits = Bits(p);
    if (Processor != Dec)
    {
      float value;
      std::memcpy(&value, &bits, sizeof(value));
      return value;
    }
    const int exponent = static_cast<int>(bits >> 23 & 0xFF);
    const bool negative = (bits >> 31) != 0;
    if (exponent == 0)
    {
      // Zero; with the sign bit, VAX's reserved operand, which is no number.
      return negative ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    }
    const double magnitude =
      std::ldexp(1.0 + static_cast<double>(bits & 0x7FFFFF) / 8388608.0, exponent - 129);
    return negative ? -magnitude : magnitude;
  }

  // False when the processor's reals cannot hold `value` (too large, or not finite).
  static bool PutReal(unsigned char* p, double value)
  {
    const auto single = static_cast<float>(value);
    if (!std::isfinite(single))
    {
      return false;
    }
    std::uint32_t bits;
    if (Processor != Dec)
    {
      std::memcpy(&bits, &single, sizeof(bits));
    }
    else if (single == 0.0f)
    {
      bits = 0;
    }
    else
    {
      int exponent = 0;
      const float fraction = std::frexp(std::fabs(single), &exponent); // in [0.5, 1)
      const int biased = exponent + 128;
      if (biased > 255)
      {
        return false;
      }
      if (biased < 1)
      {
        bits = 0; // below VAX's smallest magnitude: zero
      }
      else
      {
        const auto significand =
          static_cast<std::uint32_t>(std::ldexp(fraction, 24)) & 0x7FFFFF; // after the 1
        bits = (single < 0 ? 0x80000000u : 0u) | std::uint32_t(biased) << 23 | significand;
      }
    }
    unsigned char bytes[4] = { static_cast<unsigned char>(bits & 0xFF),
      static_cast<unsigned char>(bits >> 8 & 0xFF), static_cast<unsigned char>(bits >> 16 & 0xFF),
      static_cast<unsigned char>(bits >> 24) };
    static const int order[3][4] = { { 0, 1, 2, 3 }, { 2, 3, 0, 1 }, { 3, 2, 1, 0 } };
    for (int i = 0; i < 4; ++i)
    {
      p[i] = bytes[order[Processor - 1][i]];
    }
    return true;
  }
};

// Calls `f` with the Numbers of a processor type known only at run time.
template<typename F>
decltype(auto) WithNumbers(int processor, F&& f)
{
  switch (processor)
  {
    case Dec:
      return f(Numbers<Dec>());
    case Mips:
      return f(Numbers<Mips>());
    default:
      return f(Numbers<Intel>());
  }
}

struct Parameter
{
  std::string Group;
  std::string Name;
  int Type = 0; // bytes per element: -1 characters, 1 bytes, 2 integers, 4 reals
  std::vector<std::size_t> Dimensions;
  std::size_t Data = 0; // offset of its values in the parameter section
  std::size_t Elements() const
  {
    std::size_t count = 1;
    for (const std::size_t d : this->Dimensions)
    {
      count *= d;
    }
    return count;
  }
  std::string Title() const { return this->Group + ":" + this->Name; }
};

std::string Upper(std::string text)
{
  for (char& c : text)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return text;
}

// Everything of a C3D but its frames: where they are and how they are stored, read from
// the header block and the parameter section.
struct Layout
{
  std::string Name; // of the file, for messages
  int Processor = Intel;
  std::vector<unsigned char> Header;     // the first block
  std::vector<unsigned char> Parameters; // the parameter section, whole
  std::vector<Parameter> List;
  std::size_t Points = 0;
  std::size_t AnalogPerFrame = 0; // analog samples stored after the points of a frame
  bool FloatStorage = false;
  double Scale = 1.0; // of integer storage
  double Rate = 0.0;
  std::uint64_t DataOffset = 0;
  std::uint64_t FrameBytes = 0;
  std::uint64_t Frames = 0;
  std::uint64_t FirstFrame = 1;
  std::vector<std::string> Labels; // unique joint names, one per point
  std::string LengthUnit = "mm";
  std::vector<std::string> Warnings;

  [[noreturn]] void Fail(const std::string& what) const { throw Error(this->Name + ": " + what); }

  const Parameter* Find(const char* group, const char* name) const
  {
    for (const Parameter& p : this->List)
    {
      if (p.Group == group && p.Name == name)
      {
        return &p;
      }
    }
    return nullptr;
  }

  const unsigned char* ValueAt(const Parameter& p, std::size_t index) const
  {
    return this->Parameters.data() + p.Data + index * static_cast<std::size_t>(std::abs(p.Type));
  }

  // Element `index` of a numeric parameter; 16-bit integers read unsigned, as C3D's counts
  // and block numbers are.
  double Number(const Parameter& p, std::size_t index = 0) const
  {
    if (p.Type == -1 || index >= p.Elements())
    {
      this->Fail("parameter " + p.Title() + " has no number " + std::to_string(index + 1));
    }
    const unsigned char* at = this->ValueAt(p, index);
    return WithNumbers(this->Processor,
      [&](auto numbers) -> double
      {
        using N = decltype(numbers);
        return p.Type == 1 ? at[0] : p.Type == 2 ? N::Word(at) : N::Real(at);
      });
  }

  // The strings of a character parameter: its first dimension is their length.
  std::vector<std::string> Strings(const Parameter& p) const
  {
    if (p.Type != -1)
    {
      this->Fail("parameter " + p.Title() + " should hold text");
    }
    std::vector<std::string> strings;
    if (p.Dimensions.empty())
    {
      strings.emplace_back(reinterpret_cast<const char*>(this->ValueAt(p, 0)), 1);
    }
    else
    {
      const std::size_t length = p.Dimensions[0];
      const std::size_t count = length == 0 ? 0 : p.Elements() / length;
      for (std::size_t i = 0; i < count; ++i)
      {
        strings.emplace_back(reinterpret_cast<const char*>(this->ValueAt(p, i * length)), length);
      }
    }
    for (std::string& s : strings)
    {
      const std::size_t end = s.find_last_not_of(std::string(" \0", 2));
      s.erase(end == std::string::npos ? 0 : end + 1);
    }
    return strings;
  }
};

void ReadParameterRecords(Layout& layout)
{
  const std::vector<unsigned char>& section = layout.Parameters;
  std::vector<std::pair<int, std::string>> groups;
  WithNumbers(layout.Processor,
    [&](auto numbers)
    {
      using N = decltype(numbers);
      std::size_t at = 4;
      while (at + 2 <= section.size())
      {
        const int length = std::abs(static_cast<int>(static_cast<signed char>(section[at])));
        const int id = static_cast<signed char>(section[at + 1]);
        if (length == 0 || id == 0)
        {
          break; // the end of the records
        }
        const std::size_t body = at + 2 + static_cast<std::size_t>(length) + 2;
        if (body > section.size())
        {
          layout.Fail(
            "the parameter section ends inside the record at its byte " + std::to_string(at + 1));
        }
        const std::string name =
          Upper(std::string(reinterpret_cast<const char*>(&section[at + 2]), length));
        const auto offset = static_cast<std::int16_t>(N::Word(&section[body - 2]));
        if (id < 0)
        {
          groups.emplace_back(-id, name);
        }
        else
        {
          Parameter p;
          p.Group = std::to_string(id); // resolved below: a group may come after
          p.Name = name;
          if (body + 2 > section.size())
          {
            layout.Fail("parameter " + name + " is cut off by the end of the parameter section");
          }
          p.Type = static_cast<signed char>(section[body]);
          const std::size_t dimensions = section[body + 1];
          if (p.Type != -1 && p.Type != 1 && p.Type != 2 && p.Type != 4)
          {
            layout.Fail("parameter " + name + " has the element size " + std::to_string(p.Type) +
                        " (expected -1, 1, 2 or 4)");
          }
          if (body + 2 + dimensions > section.size())
          {
            layout.Fail("parameter " + name + " is cut off by the end of the parameter section");
          }
          for (std::size_t d = 0; d < dimensions; ++d)
          {
            p.Dimensions.push_back(section[body + 2 + d]);
          }
          p.Data = body + 2 + dimensions;
          const std::size_t bytes = p.Elements() * static_cast<std::size_t>(std::abs(p.Type));
          if (p.Data + bytes > section.size())
          {
            layout.Fail("parameter " + name + ": its " + std::to_string(bytes) +
                        " bytes of values run past the end of the parameter section");
          }
          layout.List.push_back(std::move(p));
        }
        if (offset == 0)
        {
          break; // the last record
        }
        const long long next = static_cast<long long>(body - 2) + offset;
        if (next <= static_cast<long long>(at) || next > static_cast<long long>(section.size()))
        {
          layout.Fail("the record of " + name + " points to its next record at byte " +
                      std::to_string(next + 1) + ", outside the parameter section (" +
                      std::to_string(section.size()) + " bytes)");
        }
        at = static_cast<std::size_t>(next);
      }
    });
  for (Parameter& p : layout.List)
  {
    const int id = std::stoi(p.Group);
    auto group = std::find_if(
      groups.begin(), groups.end(), [id](const auto& entry) { return entry.first == id; });
    p.Group = group == groups.end() ? "#" + p.Group : group->second;
  }
}

// Every point a name, unique: an empty label becomes `Point<n>` (n its 1-based number), a
// label met again gets `_2`, `_3`, ... after it.
std::vector<std::string> UniqueNames(const std::vector<std::string>& labels)
{
  std::set<std::string> taken(labels.begin(), labels.end());
  std::set<std::string> used;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    std::string name = labels[i].empty() ? "Point" + std::to_string(i + 1) : labels[i];
    if (used.count(name) || (labels[i].empty() && taken.count(name)))
    {
      const std::string base = name;
      for (int n = 2; used.count(name) || taken.count(name); ++n)
      {
        name = base + "_" + std::to_string(n);
      }
    }
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

// A label as a joint name: without the blanks around it, a control character (which no
// table could hold) as '_'.
std::string Printable(std::string label)
{
  const std::size_t start = label.find_first_not_of(' ');
  label.erase(0, start == std::string::npos ? label.size() : start);
  for (char& c : label)
  {
    const auto byte = static_cast<unsigned char>(c);
    c = byte < 0x20 || byte == 0x7F ? '_' : c;
  }
  return label;
}

void ReadLabels(Layout& layout)
{
  std::vector<std::string> labels;
  bool any = false;
  for (int n = 1;; ++n)
  {
    const std::string name = n == 1 ? "LABELS" : "LABELS" + std::to_string(n);
    const Parameter* p = layout.Find("POINT", name.c_str());
    if (!p)
    {
      break;
    }
    any = true;
    for (std::string& label : layout.Strings(*p))
    {
      labels.push_back(Printable(label));
    }
  }
  if (!any)
  {
    layout.Warnings.push_back(layout.Name + ": no POINT:LABELS parameter: the points are named " +
                              "Point1 to Point" + std::to_string(layout.Points));
    labels.assign(layout.Points, std::string());
  }
  if (labels.size() < layout.Points)
  {
    layout.Fail("POINT:LABELS names " + std::to_string(labels.size()) + " of the " +
                std::to_string(layout.Points) + " points (POINT:USED)");
  }
  labels.resize(layout.Points);
  layout.Labels = UniqueNames(labels);
}

void ReadFrameRange(Layout& layout, const std::uint16_t* header)
{
  const Parameter* start = layout.Find("TRIAL", "ACTUAL_START_FIELD");
  const Parameter* end = layout.Find("TRIAL", "ACTUAL_END_FIELD");
  if (start && end && start->Type == 2 && end->Type == 2 && start->Elements() >= 2 &&
      end->Elements() >= 2)
  {
    // 32-bit frame numbers: the first word the low half.
    auto number = [&layout](const Parameter& p)
    {
      return static_cast<std::uint64_t>(layout.Number(p, 0)) +
             (static_cast<std::uint64_t>(layout.Number(p, 1)) << 16);
    };
    layout.FirstFrame = number(*start);
    const std::uint64_t last = number(*end);
    if (last < layout.FirstFrame)
    {
      layout.Fail("TRIAL:ACTUAL_END_FIELD (" + std::to_string(last) +
                  ") is before TRIAL:ACTUAL_START_FIELD (" + std::to_string(layout.FirstFrame) +
                  ")");
    }
    layout.Frames = last - layout.FirstFrame + 1;
    return;
  }
  layout.FirstFrame = header[3];
  const Parameter* longFrames = layout.Find("POINT", "LONG_FRAMES");
  const Parameter* frames = layout.Find("POINT", "FRAMES");
  const Parameter* count = longFrames && longFrames->Type == 4 ? longFrames : frames;
  double value = header[4] >= header[3] ? header[4] - header[3] + 1.0 : 0.0;
  if (count && count->Type != -1 && count->Elements() > 0)
  {
    value = layout.Number(*count);
  }
  if (!(value >= 0 && value < 9.0e15) || value != std::floor(value))
  {
    layout.Fail("POINT:FRAMES is " + std::to_string(value) + ", not a number of frames");
  }
  layout.Frames = static_cast<std::uint64_t>(value);
}

Layout ReadLayout(const ByteSource& source)
{
  Layout layout;
  layout.Name = source.Path();
  layout.Header.resize(BlockSize);
  source.Read(0, BlockSize, layout.Header.data(), "the header block");
  const unsigned parameterBlock = layout.Header[0];
  if (layout.Header[1] != PointKey)
  {
    layout.Fail("the header's second byte is " + Hex(layout.Header[1]) +
                ", not 0x50, the key of a C3D file of 3D points");
  }
  if (parameterBlock < 2)
  {
    layout.Fail("the header puts the parameter section at block " + std::to_string(parameterBlock) +
                " (the header is block 1)");
  }
  const std::uint64_t parameterOffset = (parameterBlock - 1) * std::uint64_t(BlockSize);
  unsigned char start[4];
  source.Read(parameterOffset, 4, start, "the parameter section's first bytes");
  layout.Processor = start[3] - 83;
  if (layout.Processor < Intel || layout.Processor > Mips)
  {
    layout.Fail("the processor type byte (byte 4 of block " + std::to_string(parameterBlock) +
                ") is " + std::to_string(start[3]) + ", not 84 (Intel), 85 (DEC) or 86 (MIPS)");
  }
  const std::size_t blocks = start[2] == 0 ? 1 : start[2];
  layout.Parameters.resize(blocks * BlockSize);
  source.Read(
    parameterOffset, layout.Parameters.size(), layout.Parameters.data(), "the parameter section");
  ReadParameterRecords(layout);

  WithNumbers(layout.Processor,
    [&](auto numbers)
    {
      using N = decltype(numbers);
      std::uint16_t header[12];
      for (int w = 0; w < 12; ++w)
      {
        header[w] = N::Word(&layout.Header[2 * w]);
      }
      auto number = [&layout](const char* group, const char* name, double fallback)
      {
        const Parameter* p = layout.Find(group, name);
        return p && p->Type != -1 && p->Elements() > 0 ? layout.Number(*p) : fallback;
      };
      // Counts and block numbers: whole numbers of 16 bits, whatever type they are stored in.
      auto count = [&layout, &number](const char* name, double fallback)
      {
        const double value = number("POINT", name, fallback);
        if (!(value >= 0 && value <= 65535) || value != std::floor(value))
        {
          layout.Fail("POINT:" + std::string(name) + " is " + std::to_string(value) +
                      ", not a whole number from 0 to 65535");
        }
        return static_cast<std::size_t>(value);
      };
      layout.Points = count("USED", header[1]);
      const double scale = number("POINT", "SCALE", N::Real(&layout.Header[12]));
      layout.Rate = number("POINT", "RATE", N::Real(&layout.Header[20]));
      const auto dataStart = static_cast<double>(count("DATA_START", header[8]));
      layout.AnalogPerFrame = header[2];
      ReadFrameRange(layout, header);

      if (layout.Points == 0)
      {
        layout.Fail("the file has no 3D points (POINT:USED is 0)");
      }
      if (!std::isfinite(scale) || scale == 0)
      {
        layout.Fail("POINT:SCALE is " + std::to_string(scale) + ", which scales no data");
      }
      layout.FloatStorage = scale < 0;
      layout.Scale = std::fabs(scale);
      if (!(layout.Rate > 0) || !std::isfinite(layout.Rate))
      {
        layout.Fail("POINT:RATE is " + std::to_string(layout.Rate) + ", not a frame rate");
      }
      if (dataStart < 2)
      {
        layout.Fail(
          "POINT:DATA_START is block " + std::to_string(dataStart) + " (the header is block 1)");
      }
      layout.DataOffset = static_cast<std::uint64_t>(dataStart - 1) * BlockSize;
    });

  if (layout.DataOffset > source.Size())
  {
    layout.Fail("POINT:DATA_START (block " + std::to_string(layout.DataOffset / BlockSize + 1) +
                ") is past the end of the file (" + std::to_string(source.Size()) + " bytes)");
  }
  layout.FrameBytes =
    (4 * std::uint64_t(layout.Points) + layout.AnalogPerFrame) * (layout.FloatStorage ? 4 : 2);
  // Checked against the file's size before anything is allocated for the frames.
  const std::uint64_t whole = (source.Size() - layout.DataOffset) / layout.FrameBytes;
  if (layout.Frames > whole)
  {
    layout.Fail("the parameters give " + std::to_string(layout.Frames) +
                " frames, the data section holds " + std::to_string(whole) +
                ": the file is truncated");
  }
  if (layout.Frames == 0)
  {
    layout.Fail("the file has no frames");
  }
  if (const Parameter* units = layout.Find("POINT", "UNITS"))
  {
    const std::vector<std::string> values = layout.Strings(*units);
    const std::string given = values.empty() ? std::string() : values[0];
    layout.LengthUnit = CanonicalLengthUnit(given);
    if (layout.LengthUnit.empty())
    {
      layout.Fail("POINT:UNITS is '" + given + "', not a length unit (expected mm, cm or m)");
    }
  }
  ReadLabels(layout);
  return layout;
}

// One point of a frame as the reader gives it: its coordinates, or NaN for all three when
// its residual word is negative (the sample is invalid).
template<typename N>
void DecodePoint(const Layout& layout, const unsigned char* at, double* xyz)
{
  if (layout.FloatStorage)
  {
    if (N::Real(at + 12) < 0)
    {
      xyz[0] = xyz[1] = xyz[2] = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    for (int a = 0; a < 3; ++a)
    {
      xyz[a] = N::Real(at + 4 * a);
    }
    return;
  }
  if (static_cast<std::int16_t>(N::Word(at + 6)) < 0)
  {
    xyz[0] = xyz[1] = xyz[2] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    xyz[a] = static_cast<std::int16_t>(N::Word(at + 2 * a)) * layout.Scale;
  }
}

std::string Where(const std::string& joint, std::size_t frame)
{
  return "the sample of '" + joint + "' at frame " + std::to_string(frame + 1);
}

constexpr std::size_t ChunkBytes = std::size_t(4) << 20;

std::size_t FramesPerChunk(const Layout& layout)
{
  return static_cast<std::size_t>(std::max<std::uint64_t>(1, ChunkBytes / layout.FrameBytes));
}

// Room for `count` values, not written yet: filled once, in order, rather than zeroed
// first. Large, it is asked to be backed by huge pages (where the system does so on
// request), and its second half is made present by another thread (the kernel's work of
// giving the pages, most of the time of a first read) while the first half is filled.
class UntouchedRoom
{
public:
  UntouchedRoom(std::vector<double>& values, std::size_t count)
  {
    values.reserve(count);
    char* first = nullptr;
    char* end = nullptr;
    AdviseHugePages(values.data(), count * sizeof(double), &first, &end);
    if (end <= first)
    {
      return;
    }
#ifdef MADV_POPULATE_WRITE
    const std::size_t huge = HugePageBytes;
    char* const middle = first + static_cast<std::size_t>(end - first) / 2 / huge * huge;
    if (static_cast<std::size_t>(end - middle) >= 16 * huge)
    {
      // Fails harmlessly on a kernel without it: the pages then come as they are written.
      this->Helper = std::thread([middle, end]
        { ::madvise(middle, static_cast<std::size_t>(end - middle), MADV_POPULATE_WRITE); });
    }
#endif
  }
  ~UntouchedRoom()
  {
    if (this->Helper.joinable())
    {
      this->Helper.join();
    }
  }
  UntouchedRoom(const UntouchedRoom&) = delete;
  UntouchedRoom& operator=(const UntouchedRoom&) = delete;

private:
  std::thread Helper;
};

JointTable ReadC3d(const ByteSource& source, const Progress* progress)
{
  Layout layout = ReadLayout(source);
  JointTable table;
  table.Format = "c3d";
  table.TimeUnitStated = true;
  table.LengthUnit = layout.LengthUnit;
  table.JointNames = layout.Labels;
  table.Warnings = layout.Warnings;
  const auto frames = static_cast<std::size_t>(layout.Frames);
  table.Times.resize(frames);
  for (std::size_t f = 0; f < frames; ++f)
  {
    // Frame n of the capture is at (n - 1) / rate: the first frame number offsets them.
    table.Times[f] =
      (static_cast<double>(layout.FirstFrame) - 1.0 + static_cast<double>(f)) / layout.Rate;
  }
  if (table.Times.size() > 1 && !(table.Times[1] > table.Times[0]))
  {
    layout.Fail("POINT:RATE " + std::to_string(layout.Rate) + " gives no increasing timestamps");
  }
  const UntouchedRoom room(table.Positions, frames * layout.Points * 3);
  std::vector<unsigned char> chunk;
  const std::size_t perChunk = FramesPerChunk(layout);
  WithNumbers(layout.Processor,
    [&](auto numbers)
    {
      using N = decltype(numbers);
      std::vector<double>& out = table.Positions;
      for (std::size_t first = 0; first < frames; first += perChunk)
      {
        const std::size_t count = std::min(perChunk, frames - first);
        if (progress)
        {
          progress->Report(static_cast<double>(first), static_cast<double>(frames));
        }
        chunk.resize(count * layout.FrameBytes);
        source.Read(layout.DataOffset + first * layout.FrameBytes, chunk.size(), chunk.data(),
          "the data section");
        for (std::size_t f = 0; f < count; ++f)
        {
          const unsigned char* frame = chunk.data() + f * layout.FrameBytes;
          const std::size_t pointBytes = layout.FloatStorage ? 16 : 8;
          for (std::size_t p = 0; p < layout.Points; ++p)
          {
            double xyz[3];
            DecodePoint<N>(layout, frame + p * pointBytes, xyz);
            if (std::isinf(xyz[0]) || std::isinf(xyz[1]) || std::isinf(xyz[2]))
            {
              layout.Fail(Where(layout.Labels[p], first + f) + " is infinite");
            }
            out.insert(out.end(), xyz, xyz + 3);
          }
        }
      }
    });
  table.SourceFile = source.Path();
  return table;
}

bool ClaimsC3d(std::string_view head)
{
  // The first byte is the parameter section's block (2 in most files): a control
  // character no text format starts with. Then the 0x50 key, or a parameter section
  // whose processor byte says C3D (so that a wrong key is reported as such).
  if (head.size() < 2)
  {
    return false;
  }
  const auto block = static_cast<unsigned char>(head[0]);
  // Not a tab, a line feed or a carriage return either: a table may start with those.
  if (block < 1 || block > 31 || block == '\t' || block == '\n' || block == '\r')
  {
    return false;
  }
  if (static_cast<unsigned char>(head[1]) == PointKey)
  {
    return true;
  }
  const std::size_t processor = (block - 1) * BlockSize + 3;
  return block >= 2 && processor < head.size() &&
         static_cast<unsigned char>(head[processor]) >= 84 &&
         static_cast<unsigned char>(head[processor]) <= 86;
}

JointTable ReadC3dInput(FormatInput& input)
{
  if (input.Path().empty())
  {
    const ByteSource memory(input.Head(), input.Name());
    JointTable table = ReadC3d(memory, nullptr);
    table.SourceFile.clear(); // nothing to carry over from memory
    return table;
  }
  const ByteSource file(input.Path());
  return ReadC3d(file, input.GetProgress());
}

// The C3D a recording was read from, with the point samples that differ from it replaced:
// a changed sample gets the residual word 0 (processed, as the standard says of
// interpolated or filtered points), a sample become missing is written invalid (-1, zero
// coordinates); every other byte of the file is copied as it is.
class C3dOverSourceWriter : public RecordingWriter
{
public:
  C3dOverSourceWriter(const std::string& path, const JointTable& description)
    : Source(description.SourceFile)
    , Shape(ReadLayout(this->Source))
    , File(path)
    , Target(path)
  {
    if (description.JointNames != this->Shape.Labels)
    {
      throw Error(path + ": the recording's joints are not the points of the C3D it was read " +
                  "from (" + this->Source.Path() + "), whose other data it would carry over");
    }
    if (description.LengthUnit != this->Shape.LengthUnit)
    {
      throw Error(path + ": the recording is in " + description.LengthUnit + ", its source C3D " +
                  this->Source.Path() + " in " + this->Shape.LengthUnit);
    }
    this->Names = description.JointNames;
    std::string& out = this->File.Pending();
    out.resize(static_cast<std::size_t>(this->Shape.DataOffset));
    this->Source.Read(
      0, out.size(), reinterpret_cast<unsigned char*>(&out[0]), "the header and parameters");
    this->File.Wrote();
  }

  void WriteRow(double, const double* coordinates, std::size_t count) override
  {
    const std::size_t frame = this->Rows++;
    if (frame >= this->Shape.Frames)
    {
      throw Error(this->Target + ": more poses than the " + std::to_string(this->Shape.Frames) +
                  " frames of its source C3D " + this->Source.Path());
    }
    if (count != 3 * this->Shape.Points)
    {
      throw Error(this->Target + ": a pose of " + std::to_string(count / 3) +
                  " joints for a C3D of " + std::to_string(this->Shape.Points) + " points");
    }
    // The source's frames are read a chunk at a time, and patched where they lie.
    const std::size_t frameBytes = static_cast<std::size_t>(this->Shape.FrameBytes);
    if (frame >= this->ChunkFirst + this->ChunkFrames)
    {
      this->ChunkFirst = frame;
      this->ChunkFrames = static_cast<std::size_t>(
        std::min<std::uint64_t>(FramesPerChunk(this->Shape), this->Shape.Frames - frame));
      this->Chunk.resize(this->ChunkFrames * frameBytes);
      this->Source.Read(this->Shape.DataOffset + frame * this->Shape.FrameBytes, this->Chunk.size(),
        this->Chunk.data(), "the data section");
    }
    unsigned char* at = this->Chunk.data() + (frame - this->ChunkFirst) * frameBytes;
    WithNumbers(this->Shape.Processor,
      [&](auto numbers) { this->Patch<decltype(numbers)>(at, frame, coordinates); });
    this->File.Pending().append(reinterpret_cast<const char*>(at), frameBytes);
    this->File.Wrote();
  }

  void Commit() override
  {
    if (this->Rows != this->Shape.Frames)
    {
      throw Error(this->Target + ": " + std::to_string(this->Rows) + " poses for the " +
                  std::to_string(this->Shape.Frames) + " frames of its source C3D " +
                  this->Source.Path());
    }
    // What follows the frames, if anything, as it is.
    std::uint64_t at = this->Shape.DataOffset + this->Shape.Frames * this->Shape.FrameBytes;
    while (at < this->Source.Size())
    {
      const auto size =
        static_cast<std::size_t>(std::min<std::uint64_t>(ChunkBytes, this->Source.Size() - at));
      this->Chunk.resize(size);
      this->Source.Read(at, size, this->Chunk.data(), "the end of the file");
      this->File.Pending().append(reinterpret_cast<const char*>(this->Chunk.data()), size);
      this->File.Wrote();
      at += size;
    }
    this->File.Commit();
  }

private:
  template<typename N>
  void Patch(unsigned char* frameBytes, std::size_t frame, const double* coordinates)
  {
    const Layout& shape = this->Shape;
    const std::size_t pointBytes = shape.FloatStorage ? 16 : 8;
    for (std::size_t p = 0; p < shape.Points; ++p)
    {
      unsigned char* at = frameBytes + p * pointBytes;
      double before[3];
      DecodePoint<N>(shape, at, before);
      const double* after = coordinates + 3 * p;
      bool same = true;
      bool missing = false;
      for (int a = 0; a < 3; ++a)
      {
        same =
          same && (std::isnan(before[a]) ? std::isnan(after[a])
                                         : std::memcmp(&before[a], &after[a], sizeof(double)) == 0);
        missing = missing || std::isnan(after[a]);
      }
      if (same)
      {
        continue; // the file's own bytes
      }
      if (missing)
      {
        this->Put<N>(at, { 0.0, 0.0, 0.0 }, -1, frame, p);
      }
      else
      {
        this->Put<N>(at, { after[0], after[1], after[2] }, 0, frame, p);
      }
    }
  }

  template<typename N>
  void Put(unsigned char* at, const std::array<double, 3>& xyz, int residual, std::size_t frame,
    std::size_t point)
  {
    const Layout& shape = this->Shape;
    static const char* const axes[3] = { "X", "Y", "Z" };
    for (int a = 0; a < 3; ++a)
    {
      if (shape.FloatStorage)
      {
        if (!N::PutReal(at + 4 * a, xyz[a]))
        {
          throw Error(this->Target + ": " + Where(this->Names[point], frame) + " (" + axes[a] +
                      " = " + std::to_string(xyz[a]) + ") does not fit the file's reals");
        }
        continue;
      }
      const double steps = std::round(xyz[a] / shape.Scale);
      if (!(steps >= -32767 && steps <= 32767))
      {
        throw Error(this->Target + ": " + Where(this->Names[point], frame) + " (" + axes[a] +
                    " = " + std::to_string(xyz[a]) + " " + shape.LengthUnit +
                    ") does not fit the file's 16-bit integers (POINT:SCALE " +
                    std::to_string(shape.Scale) + " holds +-" +
                    std::to_string(32767 * shape.Scale) + "); nothing is written");
      }
      N::PutWord(at + 2 * a, static_cast<std::uint16_t>(static_cast<std::int16_t>(steps)));
    }
    if (shape.FloatStorage)
    {
      N::PutReal(at + 12, residual);
    }
    else
    {
      N::PutWord(at + 6, static_cast<std::uint16_t>(static_cast<std::int16_t>(residual)));
    }
  }

  ByteSource Source;
  Layout Shape;
  AtomicFile File;
  std::string Target;
  std::vector<std::string> Names;
  std::vector<unsigned char> Chunk; // frames of the source, from ChunkFirst on
  std::size_t ChunkFirst = 0;
  std::size_t ChunkFrames = 0;
  std::uint64_t Rows = 0;
};

// The parameter section of a new C3D, Intel numbers: groups, then their parameters.
class ParameterSection
{
public:
  ParameterSection() { this->Bytes.assign(4, '\0'); }

  void Group(int id, const char* name)
  {
    this->Record(-id, name);
    this->Bytes += '\0'; // no description
    this->EndRecord();
  }

  void Words(int group, const char* name, const std::vector<std::uint16_t>& values, bool scalar)
  {
    this->Record(group, name);
    this->Bytes += static_cast<char>(2);
    this->Dimensions(
      scalar ? std::vector<std::size_t>{} : std::vector<std::size_t>{ values.size() });
    for (const std::uint16_t value : values)
    {
      unsigned char at[2];
      Numbers<Intel>::PutWord(at, value);
      this->Bytes.append(reinterpret_cast<const char*>(at), 2);
    }
    this->Bytes += '\0';
    this->EndRecord();
  }

  void Real(int group, const char* name, double value)
  {
    this->Record(group, name);
    this->Bytes += static_cast<char>(4);
    this->Dimensions({});
    unsigned char at[4];
    Numbers<Intel>::PutReal(at, value);
    this->Bytes.append(reinterpret_cast<const char*>(at), 4);
    this->Bytes += '\0';
    this->EndRecord();
  }

  // Strings padded with blanks to the longest.
  void Strings(
    int group, const std::string& name, const std::vector<std::string>& values, bool single)
  {
    std::size_t width = 1;
    for (const std::string& value : values)
    {
      width = std::max(width, value.size());
    }
    this->Record(group, name);
    this->Bytes += static_cast<char>(-1);
    this->Dimensions(single ? std::vector<std::size_t>{ width }
                            : std::vector<std::size_t>{ width, values.size() });
    for (const std::string& value : values)
    {
      this->Bytes += value;
      this->Bytes.append(width - value.size(), ' ');
    }
    this->Bytes += '\0';
    this->EndRecord();
  }

  // The section padded to whole blocks (at least `least`), its header set: the block count
  // and the processor.
  std::string Finish(std::size_t least = 1)
  {
    // The last record says it is the last with a zero offset.
    Numbers<Intel>::PutWord(reinterpret_cast<unsigned char*>(&this->Bytes[this->LastOffset]), 0);
    const std::size_t blocks = std::max(least, (this->Bytes.size() + BlockSize - 1) / BlockSize);
    if (blocks > 255)
    {
      throw Error("the C3D parameters need " + std::to_string(blocks) +
                  " blocks, more than the 255 a parameter section can have (too many or too " +
                  "long joint names)");
    }
    this->Bytes.resize(blocks * BlockSize, '\0');
    this->Bytes[2] = static_cast<char>(blocks);
    this->Bytes[3] = static_cast<char>(83 + Intel);
    return std::move(this->Bytes);
  }

private:
  void Record(int id, const std::string& name)
  {
    this->Bytes += static_cast<char>(name.size());
    this->Bytes += static_cast<char>(id);
    this->Bytes += name;
    this->LastOffset = this->Bytes.size();
    this->Bytes.append(2, '\0'); // the offset, set by EndRecord
  }

  void Dimensions(const std::vector<std::size_t>& dimensions)
  {
    this->Bytes += static_cast<char>(dimensions.size());
    for (const std::size_t d : dimensions)
    {
      this->Bytes += static_cast<char>(d);
    }
  }

  void EndRecord()
  {
    const std::size_t offset = this->Bytes.size() - this->LastOffset;
    Numbers<Intel>::PutWord(reinterpret_cast<unsigned char*>(&this->Bytes[this->LastOffset]),
      static_cast<std::uint16_t>(offset));
  }

  std::string Bytes;
  std::size_t LastOffset = 0;
};

// A new C3D from a recording read from another format: Intel numbers, float storage, the
// joint names as POINT:LABELS, the length unit as POINT:UNITS and the one frame rate of
// the timestamps as POINT:RATE. The frames are written as they come, after room for the
// header and the parameters, which are written last, once the rate and the count are known.
class NewC3dWriter : public RecordingWriter
{
public:
  NewC3dWriter(const std::string& path, const JointTable& description)
    : Target(path)
    , Names(description.JointNames)
    , Unit(description.LengthUnit)
    , File(path)
  {
    if (this->Names.empty() || this->Names.size() > 65535)
    {
      throw Error(
        path + ": a C3D holds 1 to 65535 points, not " + std::to_string(this->Names.size()));
    }
    for (const std::string& name : this->Names)
    {
      if (name.size() > 255)
      {
        throw Error(path + ": the joint name '" + name.substr(0, 40) +
                    "...' is longer than the 255 characters of a C3D label");
      }
    }
    // POINT:FRAMES is a 16-bit count up to 65535 frames, a real past it: room for the larger.
    this->Blocks = std::max(this->Parameters(1.0, 1.0, 1, 1, 0).size(),
                     this->Parameters(1.0, 1.0, 1, 70000, 0).size()) /
                   BlockSize;
    this->File.WriteText(std::string((1 + this->Blocks) * BlockSize, '\0'));
  }

  void WriteRow(double time, const double* coordinates, std::size_t count) override
  {
    if (count != 3 * this->Names.size())
    {
      throw Error(this->Target + ": a pose of " + std::to_string(count / 3) + " joints for " +
                  std::to_string(this->Names.size()) + " names");
    }
    const std::size_t frame = this->Times.size();
    this->Times.push_back(time);
    std::string& pending = this->File.Pending();
    const std::size_t at = pending.size();
    pending.resize(at + 16 * this->Names.size());
    auto* out = reinterpret_cast<unsigned char*>(&pending[at]);
    for (std::size_t p = 0; p < this->Names.size(); ++p, out += 16)
    {
      const double* xyz = coordinates + 3 * p;
      const bool missing = std::isnan(xyz[0]) || std::isnan(xyz[1]) || std::isnan(xyz[2]);
      for (int a = 0; a < 3; ++a)
      {
        const double value = missing ? 0.0 : xyz[a];
        if (!Numbers<Intel>::PutReal(out + 4 * a, value))
        {
          throw Error(this->Target + ": " + Where(this->Names[p], frame) + " (" +
                      std::to_string(value) + ") does not fit C3D's 32-bit reals");
        }
        // Of the value stored, so that the file read and written again is the same.
        this->Largest =
          std::max(this->Largest, std::fabs(static_cast<double>(static_cast<float>(value))));
      }
      Numbers<Intel>::PutReal(out + 12, missing ? -1.0 : 0.0);
    }
    this->File.Wrote();
  }

  void Commit() override
  {
    const double rate = this->FrameRate();
    const std::uint64_t first = this->FirstFrame(rate);
    const std::uint64_t last = first + this->Times.size() - 1;
    const std::size_t points = this->Names.size();
    const double scale = -(this->Largest > 0 ? this->Largest / 32000.0 : 1.0);
    const auto dataStart = static_cast<std::uint16_t>(2 + this->Blocks);
    const std::string section = this->Parameters(scale, rate, first, this->Times.size(), dataStart);

    std::string header(BlockSize, '\0');
    auto* h = reinterpret_cast<unsigned char*>(&header[0]);
    h[0] = 2;
    h[1] = PointKey;
    const std::uint16_t words[6] = { static_cast<std::uint16_t>(points), 0,
      static_cast<std::uint16_t>(std::min<std::uint64_t>(first, 65535)),
      static_cast<std::uint16_t>(std::min<std::uint64_t>(last, 65535)), 0, 0 };
    for (int w = 0; w < 6; ++w)
    {
      Numbers<Intel>::PutWord(h + 2 + 2 * w, words[w]);
    }
    Numbers<Intel>::PutReal(h + 12, scale);
    Numbers<Intel>::PutWord(h + 16, dataStart);
    Numbers<Intel>::PutReal(h + 20, rate);
    this->File.WriteAt(0, header + section);
    this->File.Commit();
  }

private:
  // The parameter section, padded to this->Blocks once that is known.
  std::string Parameters(double scale, double rate, std::uint64_t first, std::size_t frames,
    std::uint16_t dataStart) const
  {
    const std::uint64_t last = first + frames - 1;
    const std::size_t points = this->Names.size();
    ParameterSection p;
    p.Group(1, "POINT");
    p.Group(2, "ANALOG");
    p.Group(3, "TRIAL");
    p.Words(1, "USED", { static_cast<std::uint16_t>(points) }, true);
    p.Real(1, "SCALE", scale);
    p.Real(1, "RATE", rate);
    p.Words(1, "DATA_START", { dataStart }, true);
    if (frames <= 65535)
    {
      p.Words(1, "FRAMES", { static_cast<std::uint16_t>(frames) }, true);
    }
    else
    {
      p.Real(1, "FRAMES", static_cast<double>(frames));
    }
    for (std::size_t from = 0, n = 1; from < points; from += 255, ++n)
    {
      const std::vector<std::string> labels(this->Names.begin() + static_cast<long>(from),
        this->Names.begin() + static_cast<long>(std::min(points, from + 255)));
      p.Strings(1, n == 1 ? "LABELS" : "LABELS" + std::to_string(n), labels, false);
    }
    p.Strings(1, "UNITS", { this->Unit }, true);
    p.Words(2, "USED", { 0 }, true);
    p.Real(2, "RATE", rate);
    p.Words(3, "ACTUAL_START_FIELD",
      { static_cast<std::uint16_t>(first & 0xFFFF), static_cast<std::uint16_t>(first >> 16) },
      false);
    p.Words(3, "ACTUAL_END_FIELD",
      { static_cast<std::uint16_t>(last & 0xFFFF), static_cast<std::uint16_t>(last >> 16) }, false);
    try
    {
      return p.Finish(this->Blocks);
    }
    catch (const Error& error)
    {
      throw Error(this->Target + ": " + error.what());
    }
  }

  // C3D has one frame rate: the timestamps must be at it (to 1% of a frame).
  double FrameRate() const
  {
    const std::size_t n = this->Times.size();
    if (n < 2)
    {
      throw Error(this->Target + ": a C3D keeps time as a frame rate, which a recording of " +
                  std::to_string(n) + " pose does not give");
    }
    double rate = static_cast<double>(n - 1) / (this->Times[n - 1] - this->Times[0]);
    const double whole = std::round(rate);
    if (std::fabs(rate - whole) <= 1e-6 * rate)
    {
      rate = whole;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const double expected = this->Times[0] + static_cast<double>(i) / rate;
      if (!(std::fabs(this->Times[i] - expected) <= 0.01 / rate))
      {
        throw Error(
          this->Target + ": the timestamps are not at one frame rate, as C3D keeps them " +
          "(POINT:RATE): pose " + std::to_string(i + 1) + " is at " +
          std::to_string(this->Times[i]) + " s, where " + std::to_string(rate) +
          " frames per second put it at " + std::to_string(expected) + " s; write a table instead");
      }
    }
    return rate;
  }

  std::uint64_t FirstFrame(double rate) const
  {
    const double frames = this->Times[0] * rate;
    const double whole = std::round(frames);
    if (!(whole >= -1 && whole < 4.0e9) || std::fabs(frames - whole) > 0.01)
    {
      throw Error(this->Target + ": the first pose is at " + std::to_string(this->Times[0]) +
                  " s, not a whole number of frames from 0, as C3D numbers them");
    }
    return static_cast<std::uint64_t>(whole + 1); // frame 0 may be at -1 / rate
  }

  std::string Target;
  std::vector<std::string> Names;
  std::string Unit;
  AtomicFile File;
  std::size_t Blocks = 1; // of the parameter section
  std::vector<double> Times;
  double Largest = 0.0;
};

std::unique_ptr<RecordingWriter> OpenC3dWriter(
  const std::string& path, const JointTable& description)
{
  if (description.SourceFile.empty())
  {
    return std::make_unique<NewC3dWriter>(path, description);
  }
  try
  {
    return std::make_unique<C3dOverSourceWriter>(path, description);
  }
  catch (const Error& error)
  {
    const std::string what = error.what();
    if (what.rfind(path + ": ", 0) == 0)
    {
      throw;
    }
    throw Error(path + ": cannot carry over the C3D the recording was read from: " + what);
  }
}

} // namespace

const Format& C3dFormat()
{
  static const Format format{ "c3d", "C3D (Vicon, Qualisys, Motion Analysis, OpenSim)", { "c3d" },
    &ClaimsC3d, &ReadC3dInput, { "c3d" }, &OpenC3dWriter };
  return format;
}

} // namespace jitter
