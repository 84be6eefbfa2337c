// SPDX-License-Identifier: BSD-3-Clause
// MATLAB level 5 MAT-files, laid out as the reference toolbox saves a recording with SciPy's
// savemat: one 1x1 struct variable `data` whose fields are the metadata, in order, and
// `Poses`, a 1x1 struct of vectors `Timestamp`, `<Joint>_X`, `<Joint>_Y`, `<Joint>_Z`.
// matio reads and writes them. matio trusts the sizes a file declares (it allocates what a
// header claims and walks whatever follows), so a file is only handed to it once its whole
// structure up to `data` has been checked here against the bytes actually present.
//
// Metadata values, between the toolbox's Python values (MetadataValue.h) and MATLAB arrays:
//   str   <-> char row, UTF-8 (savemat's unicode_strings); '' as a 0x0 char, as savemat does.
//             Read: UTF-16 (as MATLAB writes them) as well.
//   int   <-> int64 scalar (what numpy makes of a Python int); uint64 when only that holds
//             it. Read: any integer class.
//   float <-> double scalar. Read: single as well.
//   bool  <-> logical (uint8 with the logical flag) scalar
//   None   -> NaN double, as the toolbox's save_mat does; read back as nan, as its loader
//             does, except among a processing step's parameters, where the loader (and so
//             this reader) turns NaN back into None
//   dict  <-> 1x1 struct (an empty dict: a struct without fields, as savemat writes it)
//   list   -> a list of ints, of floats or of bools: a 1xN row of that class (savemat's
//             numpy array); [] as a 0x0 double (savemat's empty array); any other list, and
//             a list of one item (which a 1x1 array would read back as the item alone), a
//             1xN cell array of the items. A list of dicts is thus a cell array of structs,
//             as savemat writes one. A list of str is a cell array of char rows: savemat
//             makes numpy pad the strings into a char matrix, which reads back with the
//             padding; the cell keeps each string as it is, and loadmat reads it as a list.
//          <- cell arrays and struct arrays read as lists; numeric, logical and char arrays
//             of several rows as lists of their rows (numpy's squeeze and tolist).
// Field names: savemat writes a dict key as it is when it is ASCII and starts with neither
// '_' nor a digit (those it drops without a word; non-ASCII ones it cannot encode); any
// other character, a space among them, it keeps, and loadmat reads it back. The toolbox's
// own keys have spaces ("Date recording", "Number of poses"), so a key is written as
// savemat writes it, and a key savemat would drop or could not write is refused with an
// error naming it, as is one longer than MATLAB's 63 characters (savemat's default limit
// is 31; loadmat reads longer ones). A mangled name would read back in the toolbox as
// another key. MATLAB's own rule for names is stricter (a letter, then letters, digits
// and underscores): a name with a space is reachable there only as s.('Date recording').
#include "AtomicFile.h"
#include "Format.h"
#include "JitterError.h"
#include "MatioLibrary.h"
#include "MetadataValue.h"
#include "TextEncoding.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <sys/stat.h>
#include <type_traits>
#include <unistd.h>
#include <utility>

namespace jitter
{
namespace
{

constexpr std::size_t HeaderBytes = 128;
constexpr std::string_view Signature = "MATLAB 5.0 MAT-file";
constexpr std::string_view HdfSignature = "MATLAB 7.3 MAT-file";
// Bounds no recording's file comes near, which keep a crafted file from making matio (whose
// reading is recursive and allocates per array) exhaust the stack or the memory.
constexpr int MaxDepth = 32;
constexpr std::uint64_t MaxArrays = std::uint64_t(1) << 18;
constexpr int MaxRank = 32;
constexpr std::uint32_t MaxNameBytes = 4096;
// matio counts the bytes of an array's data in an int.
constexpr std::uint64_t MaxDataBytes = 0x7fffffff;
// A level 5 file counts the bytes of a variable in 32 bits.
constexpr std::uint64_t MaxVariableBytes = 0xffffffffu - 8;
constexpr std::size_t MaxFieldName = 63; // MATLAB's namelengthmax
// Values of one metadata field: each becomes a MetadataValue, many times the bytes it had.
constexpr std::uint64_t MaxMetadataValues = std::uint64_t(1) << 20;

std::string SystemError()
{
  return std::strerror(errno);
}

std::uint64_t Padded(std::uint64_t bytes)
{
  return (bytes + 7) / 8 * 8;
}

std::string DimensionsText(const std::vector<std::uint64_t>& dims)
{
  std::string text;
  for (const std::uint64_t d : dims)
  {
    text += (text.empty() ? "" : "x") + std::to_string(d);
  }
  return text;
}

// ---------------------------------------------------------------------------------------
// matio's log: by default it prints to stderr. Its messages are kept per thread instead,
// for the errors raised here.

thread_local std::string MatioMessage;

void KeepMatioMessage(int level, char* message)
{
  if ((level & (MATIO_LOG_LEVEL_ERROR | MATIO_LOG_LEVEL_CRITICAL)) && message)
  {
    MatioMessage = message;
  }
}

// Loads matio (MatioLibrary.h) for `what` (the file, and what is done with it), and routes
// its log.
void QuietMatio(const std::string& what)
{
  static const bool routed = (Matio(what).LogInitFunc("JitterCorrection", &KeepMatioMessage), true);
  (void)routed;
  MatioMessage.clear();
}

std::string MatioSays()
{
  return MatioMessage.empty() ? std::string() : " (matio: " + MatioMessage + ")";
}

struct VarDeleter
{
  void operator()(matvar_t* var) const { Matio().VarFree(var); }
};
using Var = std::unique_ptr<matvar_t, VarDeleter>;

struct MatCloser
{
  void operator()(mat_t* mat) const { Matio().Close(mat); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;

// A file of our own in the system's temporary folder, for what matio must have as a named
// file (content in memory, what it writes): removed however the work with it ends.
class PrivateFile
{
public:
  explicit PrivateFile(const std::string& name)
  {
    std::error_code error;
    const std::filesystem::path folder = std::filesystem::temp_directory_path(error);
    if (error)
    {
      throw Error(name + ": no temporary folder for the MAT file: " + error.message());
    }
    this->Path = (folder / "jitter-mat-XXXXXX").string();
    this->Descriptor = ::mkostemp(this->Path.data(), O_CLOEXEC);
    if (this->Descriptor < 0)
    {
      throw Error(
        name + ": cannot create a temporary file in " + folder.string() + ": " + SystemError());
    }
  }
  ~PrivateFile()
  {
    ::close(this->Descriptor);
    ::unlink(this->Path.c_str());
  }
  PrivateFile(const PrivateFile&) = delete;
  PrivateFile& operator=(const PrivateFile&) = delete;

  void Write(std::string_view bytes, const std::string& name) const
  {
    while (!bytes.empty())
    {
      const ssize_t written = ::write(this->Descriptor, bytes.data(), bytes.size());
      if (written < 0 && errno == EINTR)
      {
        continue;
      }
      if (written <= 0)
      {
        throw Error(name + ": cannot write a temporary file: " + SystemError());
      }
      bytes.remove_prefix(static_cast<std::size_t>(written));
    }
  }

  std::string Path;
  int Descriptor = -1;
};

// ---------------------------------------------------------------------------------------
// The structure check. A level 5 file is a 128-byte header, then variables: each a data
// element, a tag (type, byte count; or, for at most 4 bytes, type and count in one word
// with the bytes after it) and its bytes, padded to 8. A variable is a miMATRIX element
// (array flags, dimensions, name, then its class's parts), or a miCOMPRESSED one holding a
// zlib stream of a miMATRIX element.

// Thrown by the streams when the bytes end; made into an error naming the array.
struct EndOfData
{
};
struct CorruptStream
{
  std::string What;
};

class ByteStream
{
public:
  virtual ~ByteStream() = default;
  virtual void Read(unsigned char* to, std::size_t count) = 0;
  virtual void Skip(std::uint64_t count) = 0;
  virtual std::uint64_t Offset() const = 0;
};

class FileStream final : public ByteStream
{
public:
  FileStream(int descriptor, std::uint64_t size, const std::string& name, const Progress* progress)
    : Descriptor(descriptor)
    , Size(size)
    , Name(name)
    , Reports(progress)
  {
  }

  void Seek(std::uint64_t offset) { this->At = offset; }
  std::uint64_t Offset() const override { return this->At; }
  std::uint64_t Left() const { return this->Size - std::min(this->At, this->Size); }

  void Read(unsigned char* to, std::size_t count) override
  {
    if (count == 0)
    {
      return;
    }
    if (count > this->Left())
    {
      this->At = this->Size;
      throw EndOfData();
    }
    // Tags are read 8 bytes at a time: through a window of the file, not a call each.
    if (this->At < this->WindowStart || this->At + count > this->WindowStart + this->WindowBytes)
    {
      if (count > BufferBytes)
      {
        this->ReadAt(this->At, to, count);
        this->At += count;
        this->Report();
        return;
      }
      this->WindowStart = this->At;
      this->WindowBytes =
        static_cast<std::size_t>(std::min<std::uint64_t>(BufferBytes, this->Left()));
      this->ReadAt(this->WindowStart, this->Window.get(), this->WindowBytes);
    }
    std::memcpy(to, this->Window.get() + (this->At - this->WindowStart), count);
    this->At += count;
    this->Report();
  }

  void Skip(std::uint64_t count) override
  {
    if (count > this->Left())
    {
      this->At = this->Size;
      throw EndOfData();
    }
    this->At += count;
    this->Report();
  }

private:
  void ReadAt(std::uint64_t offset, unsigned char* to, std::size_t count) const
  {
    while (count > 0)
    {
      const ssize_t got = ::pread(this->Descriptor, to, count, static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR)
      {
        continue;
      }
      if (got <= 0)
      {
        throw Error(this->Name + ": cannot read: " +
                    (got < 0 ? SystemError() : std::string("the file became shorter")));
      }
      to += got;
      count -= static_cast<std::size_t>(got);
      offset += static_cast<std::uint64_t>(got);
    }
  }

  void Report() const
  {
    if (this->Reports)
    {
      // The check is the first part of the reading; matio's takes the rest.
      this->Reports->Report(0.3 * static_cast<double>(this->At), static_cast<double>(this->Size));
    }
  }

  static constexpr std::size_t BufferBytes = std::size_t(1) << 16;
  int Descriptor;
  std::uint64_t Size;
  std::uint64_t At = 0;
  const std::string& Name;
  const Progress* Reports;
  std::unique_ptr<unsigned char[]> Window{ new unsigned char[BufferBytes] };
  std::uint64_t WindowStart = 0;
  std::size_t WindowBytes = 0;
};

// The bytes a miCOMPRESSED element inflates to, as they are consumed: nothing is held but a
// buffer, so the check costs no more memory however large the variable.
class InflateStream final : public ByteStream
{
public:
  InflateStream(FileStream& file, std::uint64_t compressed)
    : File(file)
    , InputLeft(compressed)
    , Input(new unsigned char[BufferBytes])
    , Scratch(new unsigned char[BufferBytes])
  {
    std::memset(&this->Z, 0, sizeof(this->Z));
    if (inflateInit(&this->Z) != Z_OK)
    {
      throw CorruptStream{ "cannot start inflating" };
    }
  }
  ~InflateStream() { inflateEnd(&this->Z); }
  InflateStream(const InflateStream&) = delete;
  InflateStream& operator=(const InflateStream&) = delete;

  std::uint64_t Offset() const override { return this->Produced; }

  // Inflates what is left up to the stream's end, whose checksum zlib then verifies: the
  // numbers of a corrupt stream may look as well-formed as any.
  void Finish()
  {
    while (!this->Ended)
    {
      this->Z.next_out = this->Scratch.get();
      this->Z.avail_out = BufferBytes;
      this->Step();
    }
  }

  void Read(unsigned char* to, std::size_t count) override
  {
    while (count > 0)
    {
      const std::size_t part = std::min<std::size_t>(count, std::size_t(1) << 30);
      this->Inflate(to, part);
      to += part;
      count -= part;
    }
  }

  void Skip(std::uint64_t count) override
  {
    while (count > 0)
    {
      const std::size_t part =
        static_cast<std::size_t>(std::min<std::uint64_t>(count, BufferBytes));
      this->Inflate(this->Scratch.get(), part);
      count -= part;
    }
  }

private:
  void Inflate(unsigned char* to, std::size_t count)
  {
    this->Z.next_out = to;
    this->Z.avail_out = static_cast<uInt>(count);
    while (this->Z.avail_out > 0)
    {
      if (this->Ended)
      {
        throw EndOfData();
      }
      this->Step();
    }
    this->Produced += count;
  }

  void Step()
  {
    if (this->Z.avail_in == 0)
    {
      const std::size_t take = static_cast<std::size_t>(
        std::min<std::uint64_t>({ this->InputLeft, BufferBytes, this->File.Left() }));
      if (take == 0)
      {
        throw EndOfData();
      }
      this->File.Read(this->Input.get(), take);
      this->InputLeft -= take;
      this->Z.next_in = this->Input.get();
      this->Z.avail_in = static_cast<uInt>(take);
    }
    const int result = inflate(&this->Z, Z_NO_FLUSH);
    if (result == Z_STREAM_END)
    {
      this->Ended = true;
    }
    else if (result != Z_OK && !(result == Z_BUF_ERROR && this->Z.avail_in == 0))
    {
      throw CorruptStream{ this->Z.msg ? this->Z.msg : zError(result) };
    }
  }

  FileStream& File;
  std::uint64_t InputLeft;
  std::uint64_t Produced = 0;
  bool Ended = false;
  z_stream Z;
  static constexpr std::size_t BufferBytes = std::size_t(1) << 16;
  std::unique_ptr<unsigned char[]> Input;
  std::unique_ptr<unsigned char[]> Scratch;
};

std::size_t StoredSize(std::uint32_t type)
{
  switch (type)
  {
    case MAT_T_INT8:
    case MAT_T_UINT8:
      return 1;
    case MAT_T_INT16:
    case MAT_T_UINT16:
      return 2;
    case MAT_T_INT32:
    case MAT_T_UINT32:
    case MAT_T_SINGLE:
      return 4;
    case MAT_T_DOUBLE:
    case MAT_T_INT64:
    case MAT_T_UINT64:
      return 8;
    default:
      return 0;
  }
}

const char* ClassName(int type)
{
  switch (type)
  {
    case MAT_C_CELL:
      return "cell array";
    case MAT_C_STRUCT:
      return "struct";
    case MAT_C_OBJECT:
      return "MATLAB object";
    case MAT_C_CHAR:
      return "char array";
    case MAT_C_SPARSE:
      return "sparse array";
    case MAT_C_DOUBLE:
      return "double array";
    case MAT_C_SINGLE:
      return "single array";
    case MAT_C_INT8:
      return "int8 array";
    case MAT_C_UINT8:
      return "uint8 array";
    case MAT_C_INT16:
      return "int16 array";
    case MAT_C_UINT16:
      return "uint16 array";
    case MAT_C_INT32:
      return "int32 array";
    case MAT_C_UINT32:
      return "uint32 array";
    case MAT_C_INT64:
      return "int64 array";
    case MAT_C_UINT64:
      return "uint64 array";
    case MAT_C_FUNCTION:
      return "function handle";
    case MAT_C_OPAQUE:
      return "MATLAB object (opaque)";
    default:
      return "empty array";
  }
}

bool IsNumericClass(int type)
{
  return type >= MAT_C_DOUBLE && type <= MAT_C_UINT64;
}

// Names are bytes: ASCII as every writer writes them, else taken as Latin-1, as SciPy
// decodes names.
std::string Latin1Name(const std::string& bytes)
{
  std::string name;
  for (const char c : bytes)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80)
    {
      name += c;
    }
    else
    {
      name += static_cast<char>(0xC0 | (byte >> 6));
      name += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return name;
}

// Checks a file's header and its variables up to the first one named `data`, or throws
// jitter::Error naming the file and the variable or field where the problem is.
class StructureCheck
{
public:
  StructureCheck(
    const std::string& name, int descriptor, std::uint64_t size, const Progress* progress)
    : Name(name)
    , File(descriptor, size, name, progress)
    , Size(size)
  {
  }

  void Run()
  {
    this->CheckHeader();
    std::uint64_t at = HeaderBytes;
    std::vector<std::string> names;
    while (at < this->Size)
    {
      const std::string place = "at byte " + std::to_string(at);
      this->Current = place;
      if (this->Size - at < 8)
      {
        this->Fail(place, "the file ends inside the tag of a variable: it is truncated");
      }
      this->File.Seek(at);
      const Tag tag = this->ReadTag(this->File, this->Size);
      const std::uint64_t end = this->File.Offset() + tag.Bytes;
      std::string name;
      this->Variable = place;
      try
      {
        this->Compressed = tag.Type == MAT_T_COMPRESSED;
        if (!tag.Small && tag.Type == MAT_T_MATRIX)
        {
          name = this->CheckArray(this->File, end, place, 0, Role::Variable);
        }
        else if (!tag.Small && tag.Type == MAT_T_COMPRESSED)
        {
          InflateStream inflated(this->File, tag.Bytes);
          const Tag inner = this->ReadTag(inflated, std::numeric_limits<std::uint64_t>::max());
          if (inner.Small || inner.Type != MAT_T_MATRIX)
          {
            this->Fail(place, "its compressed data is not an array (miMATRIX)");
          }
          name =
            this->CheckArray(inflated, 8 + std::uint64_t(inner.Bytes), place, 0, Role::Variable);
          this->Current = this->Variable;
          inflated.Finish();
        }
        else
        {
          this->Fail(place, "an element of type " + std::to_string(tag.Type) +
                              " where a variable (miMATRIX or miCOMPRESSED) should be");
        }
      }
      catch (const EndOfData&)
      {
        this->Fail(this->Current, "the file ends inside it: it is truncated");
      }
      catch (const CorruptStream& corrupt)
      {
        this->Fail(this->Variable, "its compressed data is corrupt (zlib: " + corrupt.What + ")");
      }
      if (end > this->Size)
      {
        this->Fail(
          name.empty() ? place : name, "declares " + std::to_string(tag.Bytes) +
                                         " bytes, but the file ends before: it is truncated");
      }
      if (name == "data")
      {
        return;
      }
      names.push_back(name.empty() ? place : name);
      at = end;
    }
    std::string held;
    for (const std::string& n : names)
    {
      held += (held.empty() ? "" : ", ") + n;
    }
    throw Error(
      this->Name +
      ": no variable 'data' (the reference toolbox keeps a recording in one struct "
      "variable named data); " +
      (held.empty() ? std::string("the file holds no variable") : "the file holds: " + held));
  }

private:
  enum class Role
  {
    Variable, // a variable of the file: named
    Element   // a cell's element or a struct's field: unnamed
  };

  struct Tag
  {
    std::uint32_t Type = 0;
    std::uint32_t Bytes = 0;
    bool Small = false;
    unsigned char Data[4] = { 0, 0, 0, 0 };
  };

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const
  {
    throw Error(this->Name + ": variable " + where + ": " + what);
  }

  std::uint32_t Word(const unsigned char* p) const
  {
    return this->BigEndian ? std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 |
                               std::uint32_t(p[2]) << 8 | p[3]
                           : std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 |
                               std::uint32_t(p[1]) << 8 | p[0];
  }

  void CheckHeader()
  {
    unsigned char header[HeaderBytes];
    const std::size_t have =
      static_cast<std::size_t>(std::min<std::uint64_t>(this->Size, HeaderBytes));
    this->File.Seek(0);
    this->File.Read(header, have);
    const std::string_view text(reinterpret_cast<const char*>(header), have);
    if (text.substr(0, HdfSignature.size()) == HdfSignature)
    {
      throw Error(this->Name +
                  ": a MATLAB 7.3 MAT-file (HDF5): only level 5 MAT-files are read (as SciPy's "
                  "savemat or MATLAB's save -v7 write them)");
    }
    if (text.substr(0, Signature.size()) != Signature)
    {
      throw Error(
        this->Name + ": not a MAT-file: it does not start with '" + std::string(Signature) + "'");
    }
    if (have < HeaderBytes)
    {
      throw Error(this->Name + ": the MAT-file ends inside its 128-byte header (" +
                  std::to_string(have) + " bytes): it is truncated");
    }
    if (header[126] == 'I' && header[127] == 'M')
    {
      this->BigEndian = false;
    }
    else if (header[126] == 'M' && header[127] == 'I')
    {
      this->BigEndian = true;
    }
    else
    {
      throw Error(this->Name + ": not a level 5 MAT-file: bytes 127-128 should be 'IM' or 'MI'");
    }
    const unsigned version = this->BigEndian ? unsigned(header[124]) << 8 | header[125]
                                             : unsigned(header[125]) << 8 | header[124];
    if (version != 0x0100)
    {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "%04x", version);
      throw Error(this->Name + ": MAT-file version 0x" + hex + ", not level 5 (0x0100)");
    }
  }

  // A tag that must end by `end`.
  Tag ReadTag(ByteStream& s, std::uint64_t end)
  {
    this->Within(s, end, 8);
    unsigned char bytes[8];
    s.Read(bytes, 8);
    Tag tag;
    const std::uint32_t first = this->Word(bytes);
    if (first >> 16 != 0)
    {
      tag.Small = true;
      tag.Type = first & 0xffff;
      tag.Bytes = first >> 16;
      if (tag.Bytes > 4)
      {
        this->Fail(this->Current,
          "a small data element of " + std::to_string(tag.Bytes) + " bytes (at most 4 fit in one)");
      }
      std::memcpy(tag.Data, bytes + 4, 4);
    }
    else
    {
      tag.Type = first;
      tag.Bytes = this->Word(bytes + 4);
    }
    return tag;
  }

  void Within(ByteStream& s, std::uint64_t end, std::uint64_t bytes) const
  {
    const std::uint64_t at = s.Offset();
    if (at > end || bytes > end - at)
    {
      this->Fail(this->Current, "an element of " + std::to_string(bytes) +
                                  " bytes runs past the end of its array (" +
                                  std::to_string(at > end ? 0 : end - at) + " bytes left)");
    }
  }

  // The body of a full (not small) element of `bytes` bytes, padded to 8, skipped.
  void SkipBody(ByteStream& s, std::uint64_t end, const Tag& tag)
  {
    if (!tag.Small)
    {
      this->Within(s, end, Padded(tag.Bytes));
      s.Skip(Padded(tag.Bytes));
    }
  }

  // The array whose miMATRIX tag was just read, ending at `end`; gives its name. Every
  // array matio would walk (the variables before `data`, `data` itself and everything in
  // them) is checked whole; the variables that are neither `data` nor hold other arrays
  // only as far as matio reads them to find `data`.
  std::string CheckArray(ByteStream& s, std::uint64_t end, std::string where, int depth, Role role)
  {
    const std::string outer = this->Current;
    this->Current = where;
    if (role == Role::Variable)
    {
      this->CountArray(where);
    }
    if (depth > MaxDepth)
    {
      this->Fail(where, "arrays nested more than " + std::to_string(MaxDepth) + " deep");
    }
    const Tag flagsTag = this->ReadTag(s, end);
    if (flagsTag.Small || flagsTag.Type != MAT_T_UINT32 || flagsTag.Bytes != 8)
    {
      this->Fail(where, "malformed array flags");
    }
    unsigned char flags[8];
    s.Read(flags, 8);
    const std::uint32_t flagWord = this->Word(flags);
    const int type = static_cast<int>(flagWord & 0xff);
    const bool complex = (flagWord & MAT_F_COMPLEX) != 0;
    if (role == Role::Variable && !this->Compressed &&
        (type == MAT_C_OPAQUE || type == MAT_C_FUNCTION))
    {
      // matio walks into these looking for dimensions and a name they do not have.
      this->Fail(where, std::string("a ") + ClassName(type) +
                          " stored uncompressed before the variable data, which matio cannot "
                          "step over");
    }
    if (type == MAT_C_OPAQUE)
    {
      // No dimensions follow; matio skips such a compressed variable by its size.
      if (role == Role::Variable)
      {
        s.Skip(end - s.Offset());
        this->Current = outer;
        return std::string();
      }
      this->Fail(where, std::string("a ") + ClassName(type) + ", which is not read");
    }
    if (type < MAT_C_CELL || type > MAT_C_FUNCTION)
    {
      this->Fail(where, "unknown array class " + std::to_string(type));
    }

    const Tag dimsTag = this->ReadTag(s, end);
    if (dimsTag.Small || dimsTag.Type != MAT_T_INT32 || dimsTag.Bytes % 4 != 0 ||
        dimsTag.Bytes / 4 < 2 || dimsTag.Bytes / 4 > MaxRank)
    {
      this->Fail(where,
        "malformed dimensions (2 to " + std::to_string(MaxRank) + " 32-bit integers expected)");
    }
    const std::size_t rank = dimsTag.Bytes / 4;
    std::vector<std::uint64_t> dims(rank);
    unsigned char dimBytes[4 * MaxRank + 4];
    this->Within(s, end, Padded(dimsTag.Bytes));
    s.Read(dimBytes, static_cast<std::size_t>(Padded(dimsTag.Bytes)));
    std::uint64_t count = 1;
    bool overflow = false;
    for (std::size_t d = 0; d < rank; ++d)
    {
      dims[d] = this->Word(dimBytes + 4 * d);
      if (dims[d] > 0x7fffffff)
      {
        this->Fail(where, "a negative dimension");
      }
      overflow =
        overflow || (dims[d] != 0 && count > std::numeric_limits<std::uint64_t>::max() / dims[d]);
      count *= dims[d];
    }
    if (overflow)
    {
      this->Fail(where, "dimensions " + DimensionsText(dims) + " overflow");
    }

    const Tag nameTag = this->ReadTag(s, end);
    if (nameTag.Type != MAT_T_INT8)
    {
      this->Fail(where, "malformed array name");
    }
    bool deep = role == Role::Element;
    if (role == Role::Variable)
    {
      std::string name;
      if (nameTag.Small)
      {
        name.assign(reinterpret_cast<const char*>(nameTag.Data), nameTag.Bytes);
      }
      else
      {
        if (nameTag.Bytes > MaxNameBytes)
        {
          this->Fail(where, "a name of " + std::to_string(nameTag.Bytes) + " bytes");
        }
        this->Within(s, end, Padded(nameTag.Bytes));
        std::vector<unsigned char> bytes(static_cast<std::size_t>(Padded(nameTag.Bytes)));
        s.Read(bytes.data(), bytes.size());
        name.assign(bytes.begin(), bytes.begin() + nameTag.Bytes);
      }
      name = Latin1Name(name.substr(0, name.find('\0')));
      if (!name.empty())
      {
        where = name;
        this->Current = where;
        this->Variable = where;
      }
      deep = name == "data" || type == MAT_C_CELL || type == MAT_C_STRUCT;
    }
    else if (!nameTag.Small && nameTag.Bytes != 0)
    {
      // matio reads these names from the tag alone.
      this->Fail(where, "a name on an array inside another");
    }

    if (!deep)
    {
      s.Skip(end - s.Offset());
      this->Current = outer;
      return where;
    }
    const std::string shape = "a " + DimensionsText(dims) + " " + ClassName(type);
    switch (type)
    {
      case MAT_C_CELL:
        this->CheckCount(s, end, where, shape, count);
        for (std::uint64_t i = 0; i < count; ++i)
        {
          this->CheckElement(s, end, where + "{" + std::to_string(i + 1) + "}", depth + 1);
        }
        break;
      case MAT_C_STRUCT:
        this->CheckStruct(s, end, where, shape, count, depth);
        break;
      case MAT_C_CHAR:
        if (complex)
        {
          this->Fail(where, "complex characters");
        }
        this->CheckCharacters(s, end, where, shape, count);
        break;
      case MAT_C_OBJECT:
      case MAT_C_SPARSE:
      case MAT_C_FUNCTION:
        this->Fail(where, std::string("a ") + ClassName(type) + ", which is not read");
      default: // numeric
        this->CheckNumbers(s, end, where, shape, count);
        if (complex)
        {
          this->CheckNumbers(s, end, where, shape, count);
        }
        break;
    }
    s.Skip(end - s.Offset());
    this->Current = outer;
    return where;
  }

  // Elements each need a tag of 8 bytes at least: more than the array's bytes can hold
  // is refused before any is looked for.
  void CheckCount(ByteStream& s, std::uint64_t end, const std::string& where,
    const std::string& shape, std::uint64_t count) const
  {
    const std::uint64_t left = end - std::min(end, s.Offset());
    if (count > left / 8)
    {
      this->Fail(where,
        shape + " of " + std::to_string(count) + " elements in " + std::to_string(left) + " bytes");
    }
  }

  // matio makes a variable of each, empty or not.
  void CountArray(const std::string& where)
  {
    if (++this->Arrays > MaxArrays)
    {
      this->Fail(where, "the file holds more than " + std::to_string(MaxArrays) + " arrays");
    }
  }

  void CheckElement(ByteStream& s, std::uint64_t end, const std::string& where, int depth)
  {
    this->Current = where;
    this->CountArray(where);
    const Tag tag = this->ReadTag(s, end);
    if (tag.Small || tag.Type != MAT_T_MATRIX)
    {
      this->Fail(where, "an element of type " + std::to_string(tag.Type) + ", not an array");
    }
    this->Within(s, end, tag.Bytes);
    if (tag.Bytes > 0) // an empty array has no parts at all
    {
      this->CheckArray(s, s.Offset() + tag.Bytes, where, depth, Role::Element);
    }
  }

  void CheckStruct(ByteStream& s, std::uint64_t end, const std::string& where,
    const std::string& shape, std::uint64_t count, int depth)
  {
    // The length of each field name: matio takes it only as a small element.
    const Tag lengthTag = this->ReadTag(s, end);
    const std::uint32_t length = lengthTag.Small ? this->Word(lengthTag.Data) : 0;
    if (!lengthTag.Small || lengthTag.Type != MAT_T_INT32 || lengthTag.Bytes != 4 || length == 0 ||
        length > MaxNameBytes)
    {
      this->Fail(where, "malformed field name length");
    }
    const Tag namesTag = this->ReadTag(s, end);
    if (namesTag.Type != MAT_T_INT8 || namesTag.Bytes % length != 0)
    {
      this->Fail(where, "malformed field names (" + std::to_string(namesTag.Bytes) +
                          " bytes in names of " + std::to_string(length) + ")");
    }
    const std::uint64_t fields = namesTag.Bytes / length;
    std::vector<std::string> names;
    if (namesTag.Small)
    {
      for (std::uint64_t f = 0; f < fields; ++f)
      {
        names.emplace_back(reinterpret_cast<const char*>(namesTag.Data + f * length), length);
      }
    }
    else
    {
      // Read a block at a time: only as many names are held as the file really has.
      this->Within(s, end, Padded(namesTag.Bytes));
      std::string all;
      unsigned char block[4096];
      while (all.size() < namesTag.Bytes)
      {
        const std::size_t take = std::min<std::size_t>(sizeof(block), namesTag.Bytes - all.size());
        s.Read(block, take);
        all.append(reinterpret_cast<const char*>(block), take);
      }
      s.Skip(Padded(namesTag.Bytes) - namesTag.Bytes);
      for (std::uint64_t f = 0; f < fields; ++f)
      {
        names.push_back(all.substr(static_cast<std::size_t>(f * length), length));
      }
    }
    for (std::string& name : names)
    {
      name = Latin1Name(name.substr(0, std::min<std::size_t>(name.find('\0'), length - 1)));
    }
    if (fields == 0)
    {
      // No bytes for its elements, but each becomes a dict of the metadata.
      this->Arrays += std::min<std::uint64_t>(count, MaxArrays);
      this->CountArray(where);
      return;
    }
    if (count > std::numeric_limits<std::uint64_t>::max() / fields)
    {
      this->Fail(where, shape + " of " + std::to_string(fields) + " fields overflows");
    }
    this->CheckCount(
      s, end, where, shape + " with " + std::to_string(fields) + " fields", count * fields);
    for (std::uint64_t e = 0; e < count; ++e)
    {
      const std::string element = count == 1 ? where : where + "(" + std::to_string(e + 1) + ")";
      for (std::uint64_t f = 0; f < fields; ++f)
      {
        this->CheckElement(s, end, element + "." + names[f], depth + 1);
      }
    }
  }

  void CheckNumbers(ByteStream& s, std::uint64_t end, const std::string& where,
    const std::string& shape, std::uint64_t count)
  {
    const Tag tag = this->ReadTag(s, end);
    const std::size_t size = StoredSize(tag.Type);
    if (size == 0)
    {
      this->Fail(
        where, "numbers stored as type " + std::to_string(tag.Type) + ", not a number type");
    }
    if (count > tag.Bytes / size || count * size != tag.Bytes)
    {
      this->Fail(where, shape + " of " + std::to_string(count) + " values, but its data holds " +
                          std::to_string(tag.Bytes / size) +
                          (tag.Bytes % size ? " and a part of one" : ""));
    }
    if (tag.Bytes > MaxDataBytes)
    {
      this->Fail(where, shape + ": more than 2 GiB of data, which matio cannot read");
    }
    this->SkipBody(s, end, tag);
  }

  void CheckCharacters(ByteStream& s, std::uint64_t end, const std::string& where,
    const std::string& shape, std::uint64_t count)
  {
    const Tag tag = this->ReadTag(s, end);
    bool fits = false;
    switch (tag.Type)
    {
      case MAT_T_UTF8: // a character takes 1 to 4 bytes
        fits = tag.Bytes >= count && tag.Bytes <= 4 * count;
        break;
      case MAT_T_UINT8:
        fits = tag.Bytes == count;
        break;
      case MAT_T_UINT16:
      case MAT_T_UTF16:
        fits = count <= MaxDataBytes / 2 && tag.Bytes == 2 * count;
        break;
      default:
        this->Fail(where, "characters stored as type " + std::to_string(tag.Type) +
                            " (UTF-8, UTF-16 or bytes expected)");
    }
    if (!fits)
    {
      this->Fail(where, shape + " of " + std::to_string(count) + " characters in " +
                          std::to_string(tag.Bytes) + " bytes");
    }
    this->SkipBody(s, end, tag);
  }

  const std::string& Name;
  FileStream File;
  std::uint64_t Size;
  bool BigEndian = false;
  std::uint64_t Arrays = 0;
  bool Compressed = false; // the variable being checked
  std::string Current;     // the array being checked, for the message when the bytes end
  std::string Variable;    // the variable being checked, for the message of a corrupt stream
};

void CheckStructure(const std::string& name, const std::string& path, const Progress* progress)
{
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0)
  {
    throw Error(name + ": cannot open: " + SystemError());
  }
  struct Closer
  {
    int Descriptor;
    ~Closer() { ::close(this->Descriptor); }
  } closer{ descriptor };
  struct stat info;
  if (::fstat(descriptor, &info) != 0 || !S_ISREG(info.st_mode))
  {
    throw Error(name + ": not a regular file (a MAT-file is read at offsets)");
  }
  StructureCheck(name, descriptor, static_cast<std::uint64_t>(info.st_size), progress).Run();
}

// ---------------------------------------------------------------------------------------
// From matio's arrays to the table.

std::vector<std::uint64_t> DimensionsOf(const matvar_t* var)
{
  std::vector<std::uint64_t> dims;
  if (var && var->dims)
  {
    for (int d = 0; d < var->rank; ++d)
    {
      dims.push_back(var->dims[d]);
    }
  }
  return dims;
}

std::uint64_t ElementsOf(const matvar_t* var)
{
  if (!var || var->rank <= 0 || !var->dims)
  {
    return 0;
  }
  std::uint64_t count = 1;
  for (int d = 0; d < var->rank; ++d)
  {
    count *= var->dims[d];
  }
  return count;
}

void AppendUtf8(std::string& out, char32_t c)
{
  detail::AppendUtf8(out, static_cast<std::uint32_t>(c));
}

// UTF-8 to code points; a byte that starts no valid sequence stands for U+FFFD.
std::vector<char32_t> DecodeUtf8(const unsigned char* p, std::size_t size)
{
  std::vector<char32_t> out;
  std::size_t i = 0;
  while (i < size)
  {
    const unsigned char c = p[i];
    std::size_t length = c < 0x80         ? 1
                         : (c >> 5) == 6  ? 2
                         : (c >> 4) == 14 ? 3
                         : (c >> 3) == 30 ? 4
                                          : 0;
    char32_t value = length == 1 ? c : length == 2 ? c & 0x1F : length == 3 ? c & 0x0F : c & 0x07;
    bool valid = length > 0 && i + length <= size;
    for (std::size_t k = 1; valid && k < length; ++k)
    {
      valid = (p[i + k] & 0xC0) == 0x80;
      value = value << 6 | (p[i + k] & 0x3F);
    }
    static const char32_t least[5] = { 0, 0, 0x80, 0x800, 0x10000 };
    if (!valid || value < least[length] || value > 0x10FFFF || (value >= 0xD800 && value < 0xE000))
    {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(value);
    i += length;
  }
  return out;
}

bool IsValidUtf8(std::string_view text)
{
  const std::vector<char32_t> points =
    DecodeUtf8(reinterpret_cast<const unsigned char*>(text.data()), text.size());
  std::string back;
  for (const char32_t c : points)
  {
    AppendUtf8(back, c);
  }
  return back == text;
}

// A value the metadata cannot hold (complex numbers): its key is left out, with a warning.
struct Unkept
{
  std::string Where;
  std::string What;
};

// Items in MATLAB's column-major order as Python's loadmat(squeeze_me) then tolist() would
// nest them: the dimensions of one dropped, the first of the others outermost.
MetadataValue Nest(const std::vector<MetadataValue>& items, const std::vector<std::uint64_t>& dims)
{
  if (items.empty())
  {
    // [], not numpy's [[], [], ...] of a 1000000x0 array: as many lists as the dimension says.
    MetadataValue list;
    list.Type = MetadataValue::Kind::List;
    return list;
  }
  std::vector<std::uint64_t> kept;
  std::vector<std::uint64_t> strides;
  std::uint64_t stride = 1;
  for (const std::uint64_t d : dims)
  {
    if (d != 1)
    {
      kept.push_back(d);
      strides.push_back(stride);
    }
    stride *= d;
  }
  struct Builder
  {
    const std::vector<MetadataValue>& Items;
    const std::vector<std::uint64_t>& Dims;
    const std::vector<std::uint64_t>& Strides;
    MetadataValue Build(std::size_t axis, std::uint64_t offset) const
    {
      MetadataValue list;
      list.Type = MetadataValue::Kind::List;
      for (std::uint64_t i = 0; i < this->Dims[axis]; ++i)
      {
        const std::uint64_t at = offset + i * this->Strides[axis];
        list.Items.push_back(
          axis + 1 == this->Dims.size() ? this->Items[at] : this->Build(axis + 1, at));
      }
      return list;
    }
  };
  if (kept.empty())
  {
    MetadataValue list;
    list.Type = MetadataValue::Kind::List;
    list.Items = items;
    return list;
  }
  return Builder{ items, kept, strides }.Build(0, 0);
}

template<typename T>
const T* DataOf(const matvar_t* var, std::uint64_t count)
{
  if (count == 0)
  {
    return nullptr;
  }
  return var->data && var->nbytes >= count * sizeof(T) ? static_cast<const T*>(var->data) : nullptr;
}

class MatReader
{
public:
  explicit MatReader(const std::string& name)
    : Name(name)
  {
  }

  JointTable Run(const std::string& path, const Progress* progress)
  {
    CheckStructure(this->Name, path, progress);
    if (progress)
    {
      progress->Report(0.3, 1.0);
      progress->Check();
    }
    QuietMatio(this->Name + ": cannot read it");
    const MatFile mat(Matio().Open(path.c_str(), MAT_ACC_RDONLY));
    if (!mat || Matio().GetVersion(mat.get()) != MAT_FT_MAT5)
    {
      throw Error(this->Name + ": matio cannot open the MAT-file" + MatioSays());
    }
    const Var data(Matio().VarRead(mat.get(), "data"));
    if (!data)
    {
      throw Error(this->Name + ": variable data: matio cannot read it" + MatioSays());
    }
    if (progress)
    {
      progress->Report(0.8, 1.0);
    }
    this->Table.Format = "mat";
    this->ReadData(data.get());
    return std::move(this->Table);
  }

private:
  [[noreturn]] void Fail(const std::string& where, const std::string& what) const
  {
    throw Error(this->Name + ": variable " + where + ": " + what);
  }

  // The fields of a 1x1 struct, in order, with their names.
  std::vector<std::pair<std::string, matvar_t*>> FieldsOf(matvar_t* var) const
  {
    std::vector<std::pair<std::string, matvar_t*>> fields;
    const unsigned count = Matio().VarGetNumberOfFields(var);
    char* const* names = Matio().VarGetStructFieldnames(var);
    for (unsigned f = 0; f < count; ++f)
    {
      std::string name = names && names[f] ? names[f] : "";
      fields.emplace_back(Latin1Name(name), Matio().VarGetStructFieldByIndex(var, f, 0));
    }
    return fields;
  }

  void ReadData(matvar_t* data)
  {
    if (data->class_type != MAT_C_STRUCT)
    {
      this->Fail("data", std::string("a ") + ClassName(data->class_type) +
                           ", not the struct of the toolbox's layout (metadata fields and Poses)");
    }
    if (ElementsOf(data) != 1)
    {
      this->Fail(
        "data", "a " + DimensionsText(DimensionsOf(data)) + " struct array, not one struct");
    }
    const auto fields = this->FieldsOf(data);
    matvar_t* poses = nullptr;
    for (const auto& [name, field] : fields)
    {
      if (name == "Poses")
      {
        if (!poses)
        {
          poses = field;
        }
        continue;
      }
      this->AddMetadata(name, field);
    }
    if (!poses)
    {
      this->Fail(
        "data", "no field Poses (the struct of the Timestamp and joint coordinate vectors)");
    }
    this->ReadPoses(poses);
  }

  void AddMetadata(const std::string& key, matvar_t* field)
  {
    const std::string where = "data." + key;
    MetadataValue value;
    try
    {
      this->Values = 0;
      value = this->ValueOf(field, where, 0);
    }
    catch (const Unkept& unkept)
    {
      this->Table.Warnings.push_back(this->Name + ": variable " + unkept.Where + ": " +
                                     unkept.What + "; the metadata key " + detail::Quote(key) +
                                     " is left out");
      return;
    }
    if (key == "processing_steps")
    {
      TidyProcessingSteps(value);
    }
    std::string text = MetadataText(value);
    if (IsLengthUnitKey(key))
    {
      const std::string unit =
        CanonicalLengthUnit(value.Type == MetadataValue::Kind::String ? value.Text : text);
      if (unit.empty())
      {
        this->Fail(where, "unknown length unit " + detail::Quote(text) + " (expected m, cm or mm)");
      }
      this->Table.LengthUnit = unit;
    }
    if (!SetMetadata(this->Table, key, std::move(text)))
    {
      this->Table.Warnings.push_back(this->Name + ": variable data." + key +
                                     ": the field appears twice; its later value is kept");
    }
  }

  // The toolbox's processing steps are a list of dicts, whose NaN parameters its loader
  // makes None again (its writer stores None as NaN). One step stored as a struct rather
  // than a cell of one is a list of one as well.
  static void TidyProcessingSteps(MetadataValue& value)
  {
    if (value.Type == MetadataValue::Kind::Dict)
    {
      MetadataValue list;
      list.Type = MetadataValue::Kind::List;
      list.Items.push_back(std::move(value));
      value = std::move(list);
    }
    if (value.Type != MetadataValue::Kind::List)
    {
      return;
    }
    for (MetadataValue& step : value.Items)
    {
      if (step.Type != MetadataValue::Kind::Dict)
      {
        continue;
      }
      for (auto& parameter : step.Fields)
      {
        if (parameter.second.Type == MetadataValue::Kind::Float &&
            std::isnan(parameter.second.Number))
        {
          parameter.second = MetadataValue();
        }
      }
    }
  }

  MetadataValue ValueOf(matvar_t* var, const std::string& where, int depth) const
  {
    MetadataValue list;
    list.Type = MetadataValue::Kind::List;
    if (!var || var->rank == 0 || var->class_type == MAT_C_EMPTY)
    {
      return list; // an empty array, as loadmat gives it
    }
    if (depth > MaxDepth)
    {
      this->Fail(where, "nested too deep");
    }
    const std::uint64_t count = ElementsOf(var);
    this->Values += count;
    if (this->Values > MaxMetadataValues)
    {
      throw Unkept{ where, "more than " + std::to_string(MaxMetadataValues) +
                             " values, too many to keep as metadata" };
    }
    const std::vector<std::uint64_t> dims = DimensionsOf(var);
    std::vector<MetadataValue> items;
    switch (var->class_type)
    {
      case MAT_C_CHAR:
        return this->CharactersOf(var, where, count);
      case MAT_C_CELL:
        if (count > 0 && !DataOf<matvar_t*>(var, count))
        {
          this->Fail(where, "matio gave no elements for it");
        }
        for (std::uint64_t i = 0; i < count; ++i)
        {
          items.push_back(this->ValueOf(Matio().VarGetCell(var, static_cast<int>(i)),
            where + "{" + std::to_string(i + 1) + "}", depth + 1));
        }
        return Nest(items, dims);
      case MAT_C_STRUCT:
      {
        const unsigned fieldCount = Matio().VarGetNumberOfFields(var);
        char* const* names = Matio().VarGetStructFieldnames(var);
        for (std::uint64_t e = 0; e < count; ++e)
        {
          MetadataValue dict;
          dict.Type = MetadataValue::Kind::Dict;
          const std::string element =
            count == 1 ? where : where + "(" + std::to_string(e + 1) + ")";
          for (unsigned f = 0; f < fieldCount; ++f)
          {
            const std::string name = Latin1Name(names && names[f] ? names[f] : "");
            MetadataValue field =
              this->ValueOf(Matio().VarGetStructFieldByIndex(var, f, static_cast<std::size_t>(e)),
                element + "." + name, depth + 1);
            auto known = std::find_if(dict.Fields.begin(), dict.Fields.end(),
              [&name](const auto& entry) { return entry.first == name; });
            if (known != dict.Fields.end())
            {
              known->second = std::move(field); // as a Python dict keeps the later one
            }
            else
            {
              dict.Fields.emplace_back(name, std::move(field));
            }
          }
          items.push_back(std::move(dict));
        }
        if (count == 1)
        {
          return std::move(items.front());
        }
        return Nest(items, dims);
      }
      default:
        break;
    }
    if (!IsNumericClass(var->class_type))
    {
      throw Unkept{ where, std::string("a ") + ClassName(var->class_type) + " is not kept" };
    }
    if (var->isComplex)
    {
      throw Unkept{ where, "complex numbers are not kept" };
    }
    for (std::uint64_t i = 0; i < count; ++i)
    {
      items.push_back(this->NumberAt(var, i, where, count));
    }
    if (count == 1)
    {
      return std::move(items.front());
    }
    return Nest(items, dims);
  }

  MetadataValue NumberAt(
    const matvar_t* var, std::uint64_t i, const std::string& where, std::uint64_t count) const
  {
    auto value = [&](auto tag) -> auto
    {
      using T = decltype(tag);
      const T* data = DataOf<T>(var, count);
      if (!data)
      {
        this->Fail(where, "matio gave no data for it");
      }
      return data[i];
    };
    if (var->isLogical)
    {
      switch (var->class_type)
      {
        case MAT_C_UINT8:
        case MAT_C_INT8:
          return MetadataValue::OfBool(value(std::uint8_t()) != 0);
        default:
          break;
      }
    }
    MetadataValue number;
    number.Type = MetadataValue::Kind::Int;
    switch (var->class_type)
    {
      case MAT_C_DOUBLE:
        return MetadataValue::OfFloat(value(double()));
      case MAT_C_SINGLE:
        return MetadataValue::OfFloat(static_cast<double>(value(float())));
      case MAT_C_INT8:
        number.Integer = std::to_string(value(std::int8_t()));
        break;
      case MAT_C_UINT8:
        number.Integer = std::to_string(value(std::uint8_t()));
        break;
      case MAT_C_INT16:
        number.Integer = std::to_string(value(std::int16_t()));
        break;
      case MAT_C_UINT16:
        number.Integer = std::to_string(value(std::uint16_t()));
        break;
      case MAT_C_INT32:
        number.Integer = std::to_string(value(std::int32_t()));
        break;
      case MAT_C_UINT32:
        number.Integer = std::to_string(value(std::uint32_t()));
        break;
      case MAT_C_INT64:
        number.Integer = std::to_string(value(std::int64_t()));
        break;
      default:
        number.Integer = std::to_string(value(std::uint64_t()));
        break;
    }
    return number;
  }

  // A char row as a str; a char matrix as the list of its rows (SciPy's chars_as_strings).
  MetadataValue CharactersOf(
    const matvar_t* var, const std::string& where, std::uint64_t count) const
  {
    std::vector<char32_t> points;
    if (count > 0)
    {
      if (!var->data)
      {
        this->Fail(where, "matio gave no characters for it");
      }
      const auto* bytes = static_cast<const unsigned char*>(var->data);
      switch (var->data_type)
      {
        case MAT_T_UTF8:
          points = DecodeUtf8(bytes, var->nbytes);
          break;
        case MAT_T_UINT16:
        case MAT_T_UTF16:
        {
          const auto* units = DataOf<std::uint16_t>(var, count);
          if (!units)
          {
            this->Fail(where, "matio gave too few characters for it");
          }
          for (std::uint64_t i = 0; i < count; ++i)
          {
            const char32_t unit = units[i];
            if (unit >= 0xD800 && unit < 0xDC00 && i + 1 < count && units[i + 1] >= 0xDC00 &&
                units[i + 1] < 0xE000)
            {
              points.push_back(0x10000 + ((unit - 0xD800) << 10) + (units[i + 1] - 0xDC00));
              ++i;
            }
            else
            {
              points.push_back(unit >= 0xD800 && unit < 0xE000 ? 0xFFFD : unit);
            }
          }
          break;
        }
        default: // bytes: Latin-1
          for (std::uint64_t i = 0; i < std::min<std::uint64_t>(count, var->nbytes); ++i)
          {
            points.push_back(bytes[i]);
          }
          break;
      }
    }
    // An empty array is '', however many rows of nothing its dimensions say.
    const std::uint64_t rows = var->rank == 2 ? var->dims[0] : 1;
    if (rows <= 1 || count == 0 || points.size() != count)
    {
      std::string text;
      for (const char32_t c : points)
      {
        AppendUtf8(text, c);
      }
      return MetadataValue::OfString(std::move(text));
    }
    MetadataValue list;
    list.Type = MetadataValue::Kind::List;
    const std::uint64_t columns = count / rows;
    for (std::uint64_t r = 0; r < rows; ++r)
    {
      std::string text;
      for (std::uint64_t c = 0; c < columns; ++c)
      {
        AppendUtf8(text, points[r + rows * c]);
      }
      list.Items.push_back(MetadataValue::OfString(std::move(text)));
    }
    return list;
  }

  // A vector of numbers, as doubles: matio's own for a double array, bit for bit, or the
  // values of another numeric class converted.
  struct ColumnValues
  {
    const double* Values = nullptr;
    std::size_t Count = 0;
    std::vector<double> Converted;
  };

  ColumnValues Column(const matvar_t* var, const std::string& where) const
  {
    ColumnValues column;
    if (!var || var->rank == 0 || var->class_type == MAT_C_EMPTY)
    {
      return column;
    }
    const std::vector<std::uint64_t> dims = DimensionsOf(var);
    const std::string shape = "a " + DimensionsText(dims) + " " + ClassName(var->class_type);
    if (!IsNumericClass(var->class_type) || var->isLogical)
    {
      this->Fail(where, (var->isLogical ? "a logical array" : shape) + ", not numbers");
    }
    if (var->isComplex)
    {
      this->Fail(where, shape + " of complex numbers");
    }
    if (std::count_if(dims.begin(), dims.end(), [](std::uint64_t d) { return d > 1; }) > 1)
    {
      this->Fail(where, shape + ": a matrix, not a vector");
    }
    const std::uint64_t count = ElementsOf(var);
    column.Count = static_cast<std::size_t>(count);
    auto convert = [&](auto tag)
    {
      using T = decltype(tag);
      const T* data = DataOf<T>(var, count);
      if (count > 0 && !data)
      {
        this->Fail(where, "matio gave no data for it");
      }
      if constexpr (std::is_same_v<T, double>)
      {
        column.Values = data;
      }
      else
      {
        column.Converted.resize(column.Count);
        for (std::size_t i = 0; i < column.Count; ++i)
        {
          column.Converted[i] = static_cast<double>(data[i]);
        }
        column.Values = column.Converted.data();
      }
    };
    switch (var->class_type)
    {
      case MAT_C_DOUBLE:
        convert(double());
        break;
      case MAT_C_SINGLE:
        convert(float());
        break;
      case MAT_C_INT8:
        convert(std::int8_t());
        break;
      case MAT_C_UINT8:
        convert(std::uint8_t());
        break;
      case MAT_C_INT16:
        convert(std::int16_t());
        break;
      case MAT_C_UINT16:
        convert(std::uint16_t());
        break;
      case MAT_C_INT32:
        convert(std::int32_t());
        break;
      case MAT_C_UINT32:
        convert(std::uint32_t());
        break;
      case MAT_C_INT64:
        convert(std::int64_t());
        break;
      default:
        convert(std::uint64_t());
        break;
    }
    return column;
  }

  static bool IsTimestampName(const std::string& name)
  {
    const std::string lower = detail::Lower(name);
    return lower == "timestamp" || lower == "timestamps";
  }

  void ReadPoses(matvar_t* poses)
  {
    const std::string where = "data.Poses";
    if (!poses || poses->rank == 0 || poses->class_type != MAT_C_STRUCT)
    {
      this->Fail(where, std::string("a ") + ClassName(poses ? poses->class_type : MAT_C_EMPTY) +
                          ", not a struct of the Timestamp and joint coordinate vectors");
    }
    if (ElementsOf(poses) != 1)
    {
      this->Fail(
        where, "a " + DimensionsText(DimensionsOf(poses)) + " struct array, not one struct");
    }
    const auto fields = this->FieldsOf(poses);
    const matvar_t* timestamp = nullptr;
    std::string timestampName;
    for (const auto& [name, field] : fields)
    {
      if (name == "Timestamp" || (!timestamp && IsTimestampName(name)))
      {
        timestamp = field;
        timestampName = name;
      }
    }
    if (timestampName.empty())
    {
      this->Fail(where, "no Timestamp field");
    }
    // Each joint's three fields, the joints in the order of their X fields.
    std::map<std::string, std::array<std::pair<const matvar_t*, std::string>, 3>> axes;
    std::vector<std::string> order;
    for (const auto& [name, field] : fields)
    {
      if (name == timestampName)
      {
        continue;
      }
      const auto [joint, axis] = detail::SplitAxisColumn(name);
      if (axis < 0 || joint.empty())
      {
        this->Table.Warnings.push_back(
          this->Name + ": variable " + where + "." + name +
          ": neither the Timestamp nor a joint's coordinate; left out");
        continue;
      }
      auto& slot = axes[std::string(joint)][static_cast<std::size_t>(axis)];
      if (!slot.second.empty())
      {
        this->Fail(where + "." + name, "the same coordinate as " + where + "." + slot.second);
      }
      slot = { field, name };
      if (axis == 0)
      {
        order.emplace_back(joint);
      }
    }
    for (const auto& [joint, slots] : axes)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        if (slots[static_cast<std::size_t>(axis)].second.empty())
        {
          static const char* const letters[3] = { "X", "Y", "Z" };
          this->Fail(where, "joint " + detail::Quote(joint) + " has no " + letters[axis] +
                              " field (" + joint + "_" + letters[axis] + ")");
        }
      }
    }
    if (order.empty())
    {
      this->Fail(where, "no joint fields (<Joint>_X, <Joint>_Y, <Joint>_Z)");
    }

    const std::string timeWhere = where + "." + timestampName;
    const ColumnValues timeColumn = this->Column(timestamp, timeWhere);
    this->Table.Times.assign(timeColumn.Values, timeColumn.Values + timeColumn.Count);
    const std::vector<double>& times = this->Table.Times;
    if (times.empty())
    {
      this->Fail(timeWhere, "empty: the recording has no poses");
    }
    for (std::size_t p = 0; p < times.size(); ++p)
    {
      if (std::isnan(times[p]))
      {
        this->Fail(timeWhere, "value " + std::to_string(p + 1) + ": the timestamp is not a number");
      }
      if (std::isinf(times[p]))
      {
        this->Fail(timeWhere, "value " + std::to_string(p + 1) + ": the timestamp is infinite");
      }
      if (p > 0 && !(times[p] > times[p - 1]))
      {
        this->Fail(timeWhere, "value " + std::to_string(p + 1) + ": " +
                                detail::TimestampOrderProblem(times[p], times[p - 1]));
      }
    }
    const std::size_t poseCount = times.size();
    const std::size_t joints = order.size();
    this->Table.JointNames = order;
    this->Table.Positions.resize(poseCount * joints * 3);
    for (std::size_t j = 0; j < joints; ++j)
    {
      const auto& slots = axes[order[j]];
      for (std::size_t axis = 0; axis < 3; ++axis)
      {
        const std::string fieldWhere = where + "." + slots[axis].second;
        const ColumnValues column = this->Column(slots[axis].first, fieldWhere);
        if (column.Count != poseCount)
        {
          this->Fail(fieldWhere, std::to_string(column.Count) + " values, " + timestampName +
                                   " has " + std::to_string(poseCount));
        }
        double* to = this->Table.Positions.data() + j * 3 + axis;
        for (std::size_t p = 0; p < poseCount; ++p, to += 3 * joints)
        {
          const double value = column.Values[p];
          if (value - value != 0.0 && value == value) // infinite, not NaN
          {
            this->Fail(fieldWhere, "value " + std::to_string(p + 1) + " is infinite");
          }
          *to = value;
        }
      }
    }
  }

  const std::string& Name;
  JointTable Table;
  mutable std::uint64_t Values = 0; // of the metadata field being read
};

JointTable ReadMat(FormatInput& input)
{
  if (!input.Path().empty())
  {
    return MatReader(input.Name()).Run(input.Path(), input.GetProgress());
  }
  const PrivateFile copy(input.Name());
  copy.Write(input.Head(), input.Name());
  return MatReader(input.Name()).Run(copy.Path, input.GetProgress());
}

bool ClaimsMat(std::string_view head)
{
  if (head.substr(0, HdfSignature.size()) == HdfSignature)
  {
    return true; // for the reader to say that only level 5 files are read
  }
  if (head.substr(0, Signature.size()) != Signature)
  {
    return false;
  }
  if (head.size() < HeaderBytes)
  {
    return true; // a truncated MAT-file, which the reader says it is
  }
  const std::string_view endian = head.substr(126, 2);
  return (endian == "IM" && head[124] == '\0' && head[125] == '\x01') ||
         (endian == "MI" && head[124] == '\x01' && head[125] == '\0');
}

// ---------------------------------------------------------------------------------------
// Writing.

// Why a key cannot be a field name as savemat writes them; empty when it can.
std::string FieldNameProblem(const std::string& name)
{
  if (name.empty())
  {
    return "it is empty";
  }
  if (name.size() > MaxFieldName)
  {
    return "it is longer than MATLAB's " + std::to_string(MaxFieldName) + " characters";
  }
  for (const char c : name)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7e)
    {
      return "it holds a character other than printable ASCII, which savemat cannot write";
    }
  }
  if (name[0] == '_' || (name[0] >= '0' && name[0] <= '9'))
  {
    return "it starts with '" + name.substr(0, 1) +
           "', and savemat (hence the reference toolbox) leaves such fields out";
  }
  return {};
}

struct WriteFailure
{
  std::string What;
};

Var Checked(matvar_t* var)
{
  if (!var)
  {
    throw WriteFailure{ "matio cannot make an array" + MatioSays() };
  }
  return Var(var);
}

Var Scalar(enum matio_classes type, enum matio_types stored, const void* value, int flags = 0)
{
  std::size_t dims[2] = { 1, 1 };
  return Checked(
    Matio().VarCreate(nullptr, type, stored, 2, dims, const_cast<void*>(value), flags));
}

Var Row(enum matio_classes type, enum matio_types stored, const void* values, std::size_t count,
  int flags = 0)
{
  std::size_t dims[2] = { count == 0 ? std::size_t(0) : std::size_t(1), count };
  return Checked(
    Matio().VarCreate(nullptr, type, stored, 2, dims, const_cast<void*>(values), flags));
}

// A struct of the fields given, which it takes.
Var StructOf(const char* name, std::vector<std::pair<std::string, Var>>& fields)
{
  std::vector<const char*> names;
  for (const auto& field : fields)
  {
    names.push_back(field.first.c_str());
  }
  names.push_back(nullptr);
  std::size_t dims[2] = { 1, 1 };
  Var out = Checked(Matio().VarCreateStruct2(name, 2, dims, names.data()));
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    Matio().VarSetStructFieldByIndex(out.get(), f, 0, fields[f].second.release());
  }
  return out;
}

bool Integer64(const std::string& digits, std::int64_t& value)
{
  errno = 0;
  char* end = nullptr;
  const long long parsed = std::strtoll(digits.c_str(), &end, 10);
  value = parsed;
  return errno == 0 && end && *end == '\0' && !digits.empty();
}

bool Unsigned64(const std::string& digits, std::uint64_t& value)
{
  if (digits.empty() || digits[0] == '-')
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long parsed = std::strtoull(digits.c_str(), &end, 10);
  value = parsed;
  return errno == 0 && end && *end == '\0';
}

// How many values the reader counts in a metadata value, at most (MaxMetadataValues).
std::uint64_t ValueCount(const MetadataValue& value)
{
  std::uint64_t count = 1;
  for (const MetadataValue& item : value.Items)
  {
    count += ValueCount(item);
  }
  for (const auto& field : value.Fields)
  {
    count += ValueCount(field.second);
  }
  return count;
}

// A metadata value as savemat writes the Python value (see the top of the file); `arrays`
// counts the arrays made.
Var ArrayOf(const MetadataValue& value, const std::string& where, std::uint64_t& arrays)
{
  ++arrays;
  using Kind = MetadataValue::Kind;
  switch (value.Type)
  {
    case Kind::None:
    {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return Scalar(MAT_C_DOUBLE, MAT_T_DOUBLE, &nan);
    }
    case Kind::Bool:
    {
      const std::uint8_t flag = value.Boolean ? 1 : 0;
      return Scalar(MAT_C_UINT8, MAT_T_UINT8, &flag, MAT_F_LOGICAL);
    }
    case Kind::Int:
    {
      std::int64_t signedValue = 0;
      std::uint64_t unsignedValue = 0;
      if (Integer64(value.Integer, signedValue))
      {
        return Scalar(MAT_C_INT64, MAT_T_INT64, &signedValue);
      }
      if (Unsigned64(value.Integer, unsignedValue))
      {
        return Scalar(MAT_C_UINT64, MAT_T_UINT64, &unsignedValue);
      }
      throw WriteFailure{ where + ": the int " + value.Integer + " does not fit 64 bits" };
    }
    case Kind::Float:
      return Scalar(MAT_C_DOUBLE, MAT_T_DOUBLE, &value.Number);
    case Kind::String:
    {
      if (!IsValidUtf8(value.Text))
      {
        throw WriteFailure{ where + ": the text is not valid UTF-8" };
      }
      const std::size_t points =
        DecodeUtf8(reinterpret_cast<const unsigned char*>(value.Text.data()), value.Text.size())
          .size();
      std::size_t dims[2] = { points == 0 ? std::size_t(0) : std::size_t(1), points };
      // matio counts a UTF-8 row's bytes from its characters, as savemat stores it.
      return Checked(Matio().VarCreate(
        nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(value.Text.data()), 0));
    }
    case Kind::Dict:
    {
      arrays += value.Fields.empty() ? 1 : 0; // as the reader counts a struct without fields
      std::vector<std::pair<std::string, Var>> fields;
      for (const auto& [key, item] : value.Fields)
      {
        const std::string problem = FieldNameProblem(key);
        if (!problem.empty())
        {
          throw WriteFailure{ where + ": the key " + detail::Quote(key) +
                              " cannot be a field name: " + problem };
        }
        for (const auto& other : fields)
        {
          if (other.first == key)
          {
            throw WriteFailure{ where + ": the key " + detail::Quote(key) + " appears twice" };
          }
        }
        fields.emplace_back(key, ArrayOf(item, where + "." + key, arrays));
      }
      return StructOf(nullptr, fields);
    }
    case Kind::List:
      break;
  }
  const std::vector<MetadataValue>& items = value.Items;
  if (items.empty())
  {
    return Row(MAT_C_DOUBLE, MAT_T_DOUBLE, nullptr, 0);
  }
  const Kind kind = items.front().Type;
  const bool same = std::all_of(
    items.begin(), items.end(), [kind](const MetadataValue& item) { return item.Type == kind; });
  if (same && items.size() > 1 && kind == Kind::Float)
  {
    std::vector<double> numbers;
    for (const MetadataValue& item : items)
    {
      numbers.push_back(item.Number);
    }
    return Row(MAT_C_DOUBLE, MAT_T_DOUBLE, numbers.data(), numbers.size());
  }
  if (same && items.size() > 1 && kind == Kind::Bool)
  {
    std::vector<std::uint8_t> flags;
    for (const MetadataValue& item : items)
    {
      flags.push_back(item.Boolean ? 1 : 0);
    }
    return Row(MAT_C_UINT8, MAT_T_UINT8, flags.data(), flags.size(), MAT_F_LOGICAL);
  }
  if (same && items.size() > 1 && kind == Kind::Int)
  {
    std::vector<std::int64_t> numbers;
    for (const MetadataValue& item : items)
    {
      std::int64_t number = 0;
      if (!Integer64(item.Integer, number))
      {
        numbers.clear();
        break;
      }
      numbers.push_back(number);
    }
    if (!numbers.empty())
    {
      return Row(MAT_C_INT64, MAT_T_INT64, numbers.data(), numbers.size());
    }
  }
  std::size_t dims[2] = { 1, items.size() };
  Var cell = Checked(Matio().VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    Var item = ArrayOf(items[i], where + "[" + std::to_string(i) + "]", arrays);
    Matio().VarSetCell(cell.get(), static_cast<int>(i), item.release());
  }
  return cell;
}

// The rows, held as columns until Commit(): a MAT-file stores each coordinate's vector
// whole, so nothing can be written before the last row.
class MatWriter final : public RecordingWriter
{
public:
  MatWriter(const std::string& path, const JointTable& description)
    : Target(path)
    , File(path)
    , Joints(description.JointNames)
  {
    // The metadata's arrays are matio's, made now: no file is written without matio.
    QuietMatio(path + ": cannot write it");
    this->PerSecond = detail::PerSecondOfUnit(description.TimeUnit);
    this->PrepareMetadata(description);
    this->PrepareJoints();
    // data, Poses and its vectors, with the metadata's arrays: what the reader accepts.
    if (this->Arrays + 2 + this->Fields.size() > MaxArrays)
    {
      throw Error(this->Target + ": the metadata and the joints make more than " +
                  std::to_string(MaxArrays) + " arrays, more than the reader accepts");
    }
    this->Columns.resize(1 + 3 * this->Joints.size());
  }

  void WriteRow(double time, const double* coordinates, std::size_t count) override
  {
    if (count != 3 * this->Joints.size())
    {
      throw Error(this->Target + ": a pose of " + std::to_string(count) +
                  " coordinates, expected " + std::to_string(3 * this->Joints.size()) +
                  " (3 per joint)");
    }
    this->Columns[0].push_back(time);
    for (std::size_t c = 0; c < count; ++c)
    {
      this->Columns[c + 1].push_back(coordinates[c]);
    }
  }

  void WriteRows(const double* times, const double* coordinates, std::size_t rows,
    std::size_t stride, std::size_t count) override
  {
    for (std::vector<double>& column : this->Columns)
    {
      // Growing by at least half again, so that many small batches copy little.
      if (column.capacity() < column.size() + rows)
      {
        column.reserve(std::max(column.size() + rows, column.capacity() + column.capacity() / 2));
      }
    }
    for (std::size_t r = 0; r < rows; ++r)
    {
      this->WriteRow(times[r], coordinates + r * stride, count);
    }
  }

  void Commit() override
  {
    const std::size_t rows = this->Columns[0].size();
    // Each vector's bytes, with its tags, must fit matio's int, and the whole variable the
    // file's 32-bit count.
    const std::uint64_t columnBytes = std::uint64_t(rows) * sizeof(double);
    if (columnBytes > MaxDataBytes - 64 ||
        columnBytes * this->Columns.size() + 64 * this->Columns.size() + (1 << 20) >
          MaxVariableBytes)
    {
      throw Error(this->Target + ": " + std::to_string(rows) + " poses of " +
                  std::to_string(this->Joints.size()) +
                  " joints are more than a level 5 MAT-file holds (4 GiB in a variable, 2 GiB "
                  "in a vector)");
    }
    for (double& time : this->Columns[0])
    {
      time = detail::TimeInFileUnit(time, this->PerSecond);
    }
    QuietMatio(this->Target + ": cannot write it");
    const PrivateFile scratch(this->Target);
    {
      MatFile mat(Matio().CreateVer(scratch.Path.c_str(),
        "MATLAB 5.0 MAT-file, Platform: posix, Created by: JitterCorrection with libmatio",
        MAT_FT_MAT5));
      if (!mat)
      {
        throw Error(this->Target + ": matio cannot create the MAT-file" + MatioSays());
      }
      Var data;
      try
      {
        data = this->BuildData();
      }
      catch (const WriteFailure& failure)
      {
        throw Error(this->Target + ": " + failure.What);
      }
      if (Matio().VarWrite(mat.get(), data.get(), MAT_COMPRESSION_NONE) != 0)
      {
        throw Error(this->Target + ": matio cannot write the MAT-file" + MatioSays());
      }
      data.reset();
      if (Matio().Close(mat.release()) != 0)
      {
        throw Error(this->Target + ": matio cannot finish the MAT-file" + MatioSays());
      }
    }
    // matio does not check its writes: a short file (a full disk) is caught by reading its
    // structure back before it replaces anything.
    CheckStructure(this->Target, scratch.Path, nullptr);
    this->CopyToTarget(scratch);
    this->File.Commit();
  }

private:
  [[noreturn]] void CannotWrite(const std::string& key, const std::string& why) const
  {
    throw Error(
      this->Target + ": cannot write the metadata key " + detail::Quote(key) + ": " + why);
  }

  // The metadata as arrays, at once: a key that cannot be written is refused before rows.
  void PrepareMetadata(const JointTable& description)
  {
    bool unitWritten = false;
    for (const auto& [key, text] : description.Metadata)
    {
      const std::string problem = FieldNameProblem(key);
      if (!problem.empty())
      {
        this->CannotWrite(key, "it cannot be a field name: " + problem);
      }
      if (key == "Poses")
      {
        this->CannotWrite(key, "the field Poses holds the poses themselves");
      }
      for (const auto& field : this->Metadata)
      {
        if (field.first == key)
        {
          this->CannotWrite(key, "it appears twice");
        }
      }
      const bool unitKey = IsLengthUnitKey(key);
      const MetadataValue value =
        unitKey ? MetadataValue::OfString(description.LengthUnit) : MetadataValueOf(text);
      if (ValueCount(value) > MaxMetadataValues)
      {
        this->CannotWrite(key, "it holds more than " + std::to_string(MaxMetadataValues) +
                                 " values, more than the reader keeps");
      }
      try
      {
        this->Metadata.emplace_back(key, ArrayOf(value, "data." + key, this->Arrays));
      }
      catch (const WriteFailure& failure)
      {
        this->CannotWrite(key, failure.What);
      }
      unitWritten = unitWritten || unitKey;
    }
    if (!unitWritten && description.LengthUnit != "m")
    {
      try
      {
        this->Metadata.emplace_back(
          "LengthUnit", ArrayOf(MetadataValue::OfString(description.LengthUnit), "data.LengthUnit",
                          this->Arrays));
      }
      catch (const WriteFailure& failure)
      {
        this->CannotWrite("LengthUnit", failure.What);
      }
    }
  }

  void PrepareJoints()
  {
    this->Fields.push_back("Timestamp");
    for (const std::string& joint : this->Joints)
    {
      for (const char* axis : { "_X", "_Y", "_Z" })
      {
        const std::string name = joint + axis;
        std::string problem = FieldNameProblem(name);
        const auto [back, backAxis] = detail::SplitAxisColumn(name);
        if (problem.empty() && (back != joint || backAxis < 0))
        {
          problem = "it would read back as another joint";
        }
        if (problem.empty() &&
            std::find(this->Fields.begin(), this->Fields.end(), name) != this->Fields.end())
        {
          problem = "the field " + name + " is there already";
        }
        if (!problem.empty())
        {
          throw Error(this->Target + ": cannot write the joint " + detail::Quote(joint) +
                      " as the field " + detail::Quote(name) + ": " + problem);
        }
        this->Fields.push_back(name);
      }
    }
  }

  Var BuildData()
  {
    std::vector<std::pair<std::string, Var>> poses;
    for (std::size_t c = 0; c < this->Columns.size(); ++c)
    {
      std::vector<double>& column = this->Columns[c];
      // The rows as savemat writes a list, 1xN; matio writes them from here, uncopied.
      std::size_t dims[2] = { 1, column.size() };
      poses.emplace_back(
        this->Fields[c], Checked(Matio().VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                           column.data(), MAT_F_DONT_COPY_DATA)));
    }
    std::vector<std::pair<std::string, Var>> fields;
    for (auto& [key, array] : this->Metadata)
    {
      fields.emplace_back(key, std::move(array));
    }
    this->Metadata.clear();
    fields.emplace_back("Poses", StructOf(nullptr, poses));
    return StructOf("data", fields);
  }

  void CopyToTarget(const PrivateFile& scratch)
  {
    std::uint64_t offset = 0;
    std::string& pending = this->File.Pending();
    char buffer[1 << 16];
    while (true)
    {
      const ssize_t got =
        ::pread(scratch.Descriptor, buffer, sizeof(buffer), static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR)
      {
        continue;
      }
      if (got < 0)
      {
        throw Error(this->Target + ": cannot read back the MAT-file matio wrote: " + SystemError());
      }
      if (got == 0)
      {
        break;
      }
      pending.append(buffer, static_cast<std::size_t>(got));
      this->File.Wrote();
      offset += static_cast<std::uint64_t>(got);
    }
  }

  std::string Target;
  AtomicFile File;
  std::vector<std::string> Joints;
  double PerSecond = 1.0;
  std::vector<std::pair<std::string, Var>> Metadata;
  std::uint64_t Arrays = 0;        // of the metadata
  std::vector<std::string> Fields; // of Poses: Timestamp, then each joint's three
  std::vector<std::vector<double>> Columns;
};

std::unique_ptr<RecordingWriter> OpenMatWriter(
  const std::string& path, const JointTable& description)
{
  return std::make_unique<MatWriter>(path, description);
}

} // namespace

const Format& MatFormat()
{
  static const Format format{ "mat", "MATLAB MAT-file", { "mat" }, &ClaimsMat, &ReadMat, { "mat" },
    &OpenMatWriter };
  return format;
}

} // namespace jitter
