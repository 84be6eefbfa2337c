// SPDX-License-Identifier: BSD-3-Clause
// Excel workbooks as the reference toolbox writes them (openpyxl, tool_functions.py's
// write_xlsx and read_xlsx). The first sheet in the workbook's order, whatever its name,
// is the table of a .tsv: a `Timestamp <Joint>_X <Joint>_Y <Joint>_Z ...` header row,
// then one row per pose. The second, when there is one, is the metadata: a key in column
// A and its value in B, or a list of values in B, C, ...; processing_steps is JSON text.
//
// A missing sample is read from an empty or absent cell, or from a text cell reading as
// NaN ("nan", "NaN"), and written as the text "nan": the toolbox takes every coordinate
// through float(), which gives NaN for that text and fails on the empty cell openpyxl
// writes for a NaN.
//
// Read with libzip and expat, each part parsed as it inflates, so that a long recording's
// XML is never held whole. Written with libzip rather than libxlsxwriter, which prints
// numbers with 16 significant digits: a quarter of random doubles would not read back the
// same. Numbers here are the shortest text that reads back to the same double.
#include "AtomicFile.h"
#include "Format.h"
#include "JitterError.h"
#include "MetadataValue.h"
#include "ShortestNumber.h"
#include "ZipLibrary.h"

#include <expat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jitter
{
namespace
{

using detail::Quote;

constexpr std::uint64_t MiB = std::uint64_t(1) << 20;
// An entry declaring more than SuspectBytes inflated from a SuspectRatio-th of that is
// refused unread: XML holding numbers deflates about tenfold, while a decompression bomb
// reaches a thousandfold.
constexpr std::uint64_t SuspectBytes = 64 * MiB;
constexpr std::uint64_t SuspectRatio = 200;
// No entry is inflated beyond these, whatever its ratio: a million poses of a hundred
// joints make a 14 GB sheet, and the other parts hold a few names.
constexpr std::uint64_t MaxSheetBytes = std::uint64_t(16) << 30;
constexpr std::uint64_t MaxPartBytes = 256 * MiB;
// Excel's grid: XFD1048576.
constexpr std::size_t MaxColumns = 16384;
constexpr std::size_t MaxRows = 1048576;
constexpr std::size_t ChunkBytes = std::size_t(256) << 10;

const char* const SheetNamespace = "http://schemas.openxmlformats.org/spreadsheetml/2006/main";
const char* const RelationshipsNamespace =
  "http://schemas.openxmlformats.org/officeDocument/2006/relationships";

std::string ColumnLetters(std::size_t column) // 1-based
{
  std::string letters;
  while (column > 0)
  {
    --column;
    letters.insert(letters.begin(), static_cast<char>('A' + column % 26));
    column /= 26;
  }
  return letters;
}

std::string CellName(std::size_t column, std::size_t row)
{
  return ColumnLetters(column) + std::to_string(row);
}

std::string_view TrimBlanks(std::string_view text)
{
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos)
  {
    return {};
  }
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

bool EndsWith(std::string_view text, std::string_view suffix)
{
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

// ---------------------------------------------------------------------------------------
// The zip container, read.

// A source callback's arguments, as libzip's ZIP_SOURCE_GET_ARGS gives them (which calls
// libzip by name, not through LibZip()): null, the error set, when `length` is too short.
template<typename Arguments>
Arguments* SourceArguments(void* data, zip_uint64_t length, zip_error_t* error)
{
  if (length < sizeof(Arguments))
  {
    LibZip().ErrorSet(error, ZIP_ER_INVAL, 0);
    return nullptr;
  }
  return static_cast<Arguments*>(data);
}

std::string ZipErrorText(zip_error_t* error)
{
  return LibZip().ErrorStrerror(error);
}

class Archive
{
public:
  explicit Archive(FormatInput& input)
    : Name(input.Name())
  {
    LibZip(this->Name + ": cannot read it");
    const std::string_view head = input.Head();
    if (head.empty())
    {
      this->Fail("the file is empty");
    }
    zip_error_t error;
    LibZip().ErrorInit(&error);
    zip_source_t* source = input.Path().empty()
                             ? LibZip().SourceBufferCreate(head.data(), head.size(), 0, &error)
                             : LibZip().SourceFileCreate(input.Path().c_str(), 0, -1, &error);
    if (source)
    {
      this->Zip = LibZip().OpenFromSource(source, ZIP_RDONLY, &error);
      if (!this->Zip)
      {
        LibZip().SourceFree(source);
      }
    }
    if (!this->Zip)
    {
      const int code = LibZip().ErrorCodeZip(&error);
      const std::string reason = ZipErrorText(&error);
      LibZip().ErrorFini(&error);
      if (code == ZIP_ER_NOZIP && head.substr(0, 4) == std::string_view("PK\x03\x04", 4))
      {
        this->Fail("the zip archive is truncated or damaged: the directory that ends it is "
                   "missing");
      }
      if (code == ZIP_ER_NOZIP)
      {
        this->Fail("not an xlsx workbook: an xlsx file is a zip archive, and this is not one");
      }
      if (code == ZIP_ER_INCONS)
      {
        this->Fail("the zip archive is damaged: its directory is inconsistent");
      }
      this->Fail("cannot open the zip archive: " + reason);
    }
    LibZip().ErrorFini(&error);
  }

  ~Archive() { LibZip().Discard(this->Zip); }
  Archive(const Archive&) = delete;
  Archive& operator=(const Archive&) = delete;

  const std::string& Source() const { return this->Name; }

  [[noreturn]] void Fail(const std::string& what) const { throw Error(this->Name + ": " + what); }

  // The index of an entry (part names are case-insensitive); -1 when absent.
  zip_int64_t Locate(const std::string& entry) const
  {
    return LibZip().NameLocate(this->Zip, entry.c_str(), ZIP_FL_NOCASE);
  }

  // Gives the bytes of an entry to feed(data, size) as they inflate. An entry declaring more
  // than `cap` bytes, or a ratio to its compressed size that no XML reaches, is refused
  // before anything is inflated; one inflating to more than it declares is stopped there.
  template<typename Feed>
  void Inflate(zip_int64_t index, const std::string& entry, std::uint64_t cap,
    const Progress* progress, Feed feed) const
  {
    zip_stat_t stat;
    LibZip().StatInit(&stat);
    if (LibZip().StatIndex(this->Zip, static_cast<zip_uint64_t>(index), 0, &stat) != 0 ||
        (stat.valid & ZIP_STAT_SIZE) == 0)
    {
      this->Fail(entry + ": cannot read its size from the zip directory");
    }
    const std::uint64_t declared = stat.size;
    const std::uint64_t packed = (stat.valid & ZIP_STAT_COMP_SIZE) ? stat.comp_size : 0;
    if (declared > cap)
    {
      this->Fail(entry + ": declares " + std::to_string(declared) +
                 " bytes once inflated, more than any recording needs (at most " +
                 std::to_string(cap) + "): refused as a decompression bomb");
    }
    if (declared > SuspectBytes && declared / std::max<std::uint64_t>(packed, 1) > SuspectRatio)
    {
      this->Fail(entry + ": declares " + std::to_string(declared) + " bytes inflated from " +
                 std::to_string(packed) + " (" +
                 std::to_string(declared / std::max<std::uint64_t>(packed, 1)) +
                 " times), far more than XML deflates: refused as a decompression bomb");
    }
    zip_file_t* file = LibZip().FopenIndex(this->Zip, static_cast<zip_uint64_t>(index), 0);
    if (!file)
    {
      zip_error_t* error = LibZip().GetError(this->Zip);
      const int code = LibZip().ErrorCodeZip(error);
      if (code == ZIP_ER_NOPASSWD || code == ZIP_ER_ENCRNOTSUPP || code == ZIP_ER_WRONGPASSWD)
      {
        this->Fail(entry + ": is encrypted (a workbook protected by a password): save it "
                           "without one");
      }
      this->Fail(entry + ": cannot inflate: " + ZipErrorText(error));
    }
    struct Closer
    {
      zip_file_t* File;
      ~Closer() { LibZip().Fclose(this->File); }
    } closer{ file };
    std::vector<char> buffer(ChunkBytes);
    std::uint64_t done = 0;
    while (true)
    {
      const zip_int64_t got = LibZip().Fread(file, buffer.data(), buffer.size());
      if (got < 0)
      {
        zip_error_t* error = LibZip().FileGetError(file);
        const int code = LibZip().ErrorCodeZip(error);
        const std::string reason = ZipErrorText(error);
        this->Fail(
          entry + (code == ZIP_ER_CRC ? ": is damaged: its checksum does not match its content"
                    : code == ZIP_ER_ZLIB || code == ZIP_ER_COMPRESSED_DATA
                      ? ": is damaged: its compressed data is invalid (" + reason + ")"
                      : ": is truncated or damaged: " + reason));
      }
      if (got == 0)
      {
        break;
      }
      done += static_cast<std::uint64_t>(got);
      if (done > declared)
      {
        this->Fail(entry + ": inflates to more than the " + std::to_string(declared) +
                   " bytes it declares: damaged, or a decompression bomb");
      }
      feed(buffer.data(), static_cast<std::size_t>(got));
      if (progress)
      {
        progress->Report(static_cast<double>(done), static_cast<double>(declared));
      }
    }
  }

private:
  std::string Name;
  zip_t* Zip = nullptr;
};

// ---------------------------------------------------------------------------------------
// XML, parsed by expat as it inflates.

// Between a namespace and a local name in the names expat gives: a byte no XML name or
// namespace holds.
constexpr XML_Char NamespaceSeparator = '\x01';

std::string_view LocalName(const XML_Char* name)
{
  const std::string_view full(name);
  const std::size_t at = full.rfind(NamespaceSeparator);
  return at == std::string_view::npos ? full : full.substr(at + 1);
}

// The attribute called `local`, in a namespace when `qualified` (r:id), in none otherwise
// (sheetId); null when absent.
const XML_Char* Attribute(const XML_Char** attributes, std::string_view local, bool qualified)
{
  for (; *attributes; attributes += 2)
  {
    const std::string_view name(attributes[0]);
    const std::size_t at = name.rfind(NamespaceSeparator);
    const bool inNamespace = at != std::string_view::npos;
    if (inNamespace == qualified && (inNamespace ? name.substr(at + 1) : name) == local)
    {
      return attributes[1];
    }
  }
  return nullptr;
}

class XmlHandler
{
public:
  virtual ~XmlHandler() = default;
  virtual void Open(std::string_view element, const XML_Char** attributes) = 0;
  virtual void Close(std::string_view element) = 0;
  virtual void Characters(std::string_view) {}
};

class XmlReader
{
public:
  XmlReader(XmlHandler& handler, std::string where)
    : Handler(handler)
    , Where(std::move(where))
    , Parser(XML_ParserCreateNS(nullptr, NamespaceSeparator))
  {
    if (!this->Parser)
    {
      throw Error(this->Where + ": cannot start an XML parser");
    }
    XML_SetUserData(this->Parser, this);
    XML_SetElementHandler(this->Parser, &XmlReader::OnOpen, &XmlReader::OnClose);
    XML_SetCharacterDataHandler(this->Parser, &XmlReader::OnCharacters);
    XML_SetStartDoctypeDeclHandler(this->Parser, &XmlReader::OnDoctype);
  }
  ~XmlReader() { XML_ParserFree(this->Parser); }
  XmlReader(const XmlReader&) = delete;
  XmlReader& operator=(const XmlReader&) = delete;

  void Feed(const char* data, std::size_t size, bool last)
  {
    if (XML_Parse(this->Parser, data, static_cast<int>(size), last ? XML_TRUE : XML_FALSE) ==
        XML_STATUS_OK)
    {
      return;
    }
    if (this->Failure)
    {
      std::rethrow_exception(this->Failure);
    }
    throw Error(this->Where + ": line " + std::to_string(XML_GetCurrentLineNumber(this->Parser)) +
                ", column " + std::to_string(XML_GetCurrentColumnNumber(this->Parser) + 1) +
                ": malformed XML: " + XML_ErrorString(XML_GetErrorCode(this->Parser)));
  }

private:
  // Exceptions do not cross expat's C frames: one is kept, the parser stopped, and it is
  // thrown again once XML_Parse has returned.
  template<typename Call>
  static void Guard(void* data, Call call)
  {
    auto* self = static_cast<XmlReader*>(data);
    if (self->Failure)
    {
      return;
    }
    try
    {
      call(*self);
    }
    catch (...)
    {
      self->Failure = std::current_exception();
      XML_StopParser(self->Parser, XML_FALSE);
    }
  }

  static void XMLCALL OnOpen(void* data, const XML_Char* name, const XML_Char** attributes)
  {
    Guard(data, [&](XmlReader& self) { self.Handler.Open(LocalName(name), attributes); });
  }

  static void XMLCALL OnClose(void* data, const XML_Char* name)
  {
    Guard(data, [&](XmlReader& self) { self.Handler.Close(LocalName(name)); });
  }

  static void XMLCALL OnCharacters(void* data, const XML_Char* text, int length)
  {
    Guard(data, [&](XmlReader& self)
      { self.Handler.Characters(std::string_view(text, static_cast<std::size_t>(length))); });
  }

  // No part of a workbook has one; refusing them leaves no entity to expand.
  static void XMLCALL OnDoctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int)
  {
    Guard(data,
      [](XmlReader& self)
      {
        throw Error(self.Where + ": a document type declaration, which no part of an xlsx "
                                 "workbook has");
      });
  }

  XmlHandler& Handler;
  std::string Where;
  XML_Parser Parser;
  std::exception_ptr Failure;
};

void ParsePart(const Archive& archive, zip_int64_t index, const std::string& entry,
  std::uint64_t cap, XmlHandler& handler, const Progress* progress = nullptr)
{
  XmlReader reader(handler, archive.Source() + ": " + entry);
  archive.Inflate(index, entry, cap, progress,
    [&reader](const char* data, std::size_t size) { reader.Feed(data, size, false); });
  reader.Feed(nullptr, 0, true);
}

// ---------------------------------------------------------------------------------------
// The package: where the workbook, its sheets and its shared strings are.

struct Relationship
{
  std::string Id;
  std::string Type;
  std::string Target;
};

class RelationshipsPart : public XmlHandler
{
public:
  void Open(std::string_view element, const XML_Char** attributes) override
  {
    if (element != "Relationship")
    {
      return;
    }
    const XML_Char* mode = Attribute(attributes, "TargetMode", false);
    if (mode && std::string_view(mode) == "External")
    {
      return;
    }
    const XML_Char* id = Attribute(attributes, "Id", false);
    const XML_Char* type = Attribute(attributes, "Type", false);
    const XML_Char* target = Attribute(attributes, "Target", false);
    if (id && type && target)
    {
      this->Found.push_back({ id, type, target });
    }
  }
  void Close(std::string_view) override {}

  std::vector<Relationship> Found;
};

// A relationship's target as a zip entry name: absolute from the package root, or relative
// to the folder of the part that has the relationship.
std::string ResolvePart(const std::string& from, const std::string& target)
{
  std::string joined;
  if (!target.empty() && target.front() == '/')
  {
    joined = target.substr(1);
  }
  else
  {
    const std::size_t slash = from.rfind('/');
    joined = (slash == std::string::npos ? std::string() : from.substr(0, slash + 1)) + target;
  }
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (start <= joined.size())
  {
    const std::size_t end = std::min(joined.find('/', start), joined.size());
    const std::string segment = joined.substr(start, end - start);
    if (segment == "..")
    {
      if (!segments.empty())
      {
        segments.pop_back();
      }
    }
    else if (!segment.empty() && segment != ".")
    {
      segments.push_back(segment);
    }
    start = end + 1;
  }
  std::string path;
  for (const std::string& segment : segments)
  {
    path += (path.empty() ? "" : "/") + segment;
  }
  return path;
}

std::string RelationshipsOf(const std::string& part)
{
  const std::size_t slash = part.rfind('/');
  const std::string folder = slash == std::string::npos ? std::string() : part.substr(0, slash + 1);
  return folder + "_rels/" + part.substr(slash == std::string::npos ? 0 : slash + 1) + ".rels";
}

struct SheetEntry
{
  std::string Name;
  std::string RelationshipId;
};

class WorkbookPart : public XmlHandler
{
public:
  void Open(std::string_view element, const XML_Char** attributes) override
  {
    if (element != "sheet")
    {
      return;
    }
    const XML_Char* name = Attribute(attributes, "name", false);
    const XML_Char* id = Attribute(attributes, "id", true);
    this->Sheets.push_back({ name ? name : "", id ? id : "" });
  }
  void Close(std::string_view) override {}

  std::vector<SheetEntry> Sheets;
};

// The text of a string item, shared (<si>) or inline (<is>): its <t>, or its runs' <t>,
// without the phonetic guides (<rPh>), as openpyxl and Excel show it.
class StringItem
{
public:
  void Open(std::string_view element)
  {
    if (element == "rPh")
    {
      ++this->Phonetic;
    }
    else if (element == "t")
    {
      this->InText = this->Phonetic == 0;
    }
  }
  void Close(std::string_view element)
  {
    if (element == "rPh")
    {
      --this->Phonetic;
    }
    else if (element == "t")
    {
      this->InText = false;
    }
  }
  void Characters(std::string_view text)
  {
    if (this->InText)
    {
      this->Text += text;
    }
  }
  void Reset()
  {
    this->Text.clear();
    this->InText = false;
    this->Phonetic = 0;
  }

  std::string Text;

private:
  bool InText = false;
  int Phonetic = 0;
};

class SharedStringsPart : public XmlHandler
{
public:
  void Open(std::string_view element, const XML_Char**) override
  {
    if (element == "si")
    {
      this->InItem = true;
      this->Item.Reset();
    }
    else if (this->InItem)
    {
      this->Item.Open(element);
    }
  }
  void Close(std::string_view element) override
  {
    if (element == "si")
    {
      this->InItem = false;
      this->Strings.push_back(std::move(this->Item.Text));
      this->Item.Reset();
    }
    else if (this->InItem)
    {
      this->Item.Close(element);
    }
  }
  void Characters(std::string_view text) override
  {
    if (this->InItem)
    {
      this->Item.Characters(text);
    }
  }

  std::vector<std::string> Strings;

private:
  bool InItem = false;
  StringItem Item;
};

// ---------------------------------------------------------------------------------------
// Worksheets: cells in row order, each handed over whole.

enum class CellKind
{
  Empty,   // no value: absent, <v/>, or a shared string index left out
  Number,  // t="n" or no t
  Text,    // shared, inline, a formula's text result, or an ISO date
  Boolean, // t="b"
  Error,   // t="e": #DIV/0!, #N/A, ...
  Unsaved  // a formula whose value was never saved
};

struct Cell
{
  std::size_t Row = 0;
  std::size_t Column = 0; // 1-based
  CellKind Kind = CellKind::Empty;
  std::string_view Value;
  std::string_view Formula; // its text, empty for none (or the follower of a shared one)
};

// Says where a cell is in messages: "<file>: sheet N, cell C7: <what>". The interface of
// TableText's, for ParseCoordinate and ParseTimestamp.
class CellPlace
{
public:
  CellPlace(const std::string& source, int sheet, std::size_t column, std::size_t row)
    : Source(source)
    , Sheet(sheet)
    , Column(column)
    , Row(row)
  {
  }
  std::size_t LineNumber() const { return 0; }
  [[noreturn]] void Fail(std::size_t, const std::string& what) const
  {
    throw Error(this->Source + ": sheet " + std::to_string(this->Sheet) + ", cell " +
                CellName(this->Column, this->Row) + ": " + what);
  }

private:
  const std::string& Source;
  int Sheet;
  std::size_t Column;
  std::size_t Row;
};

class SheetSink
{
public:
  virtual ~SheetSink() = default;
  virtual void OnCell(const Cell& cell) = 0;
  virtual void OnRowEnd(std::size_t row) = 0;
};

class WorksheetPart : public XmlHandler
{
public:
  WorksheetPart(
    const std::string& source, int sheet, const std::vector<std::string>* shared, SheetSink& sink)
    : Source(source)
    , Sheet(sheet)
    , Shared(shared)
    , Sink(sink)
  {
  }

  void Open(std::string_view element, const XML_Char** attributes) override
  {
    if (!this->InData)
    {
      this->InData = element == "sheetData";
      return;
    }
    if (this->InCell)
    {
      if (element == "v")
      {
        this->InValue = true;
        this->HasValue = true;
      }
      else if (element == "f")
      {
        this->InFormula = true;
        this->HasFormula = true;
      }
      else if (element == "is")
      {
        this->InInline = true;
      }
      else if (this->InInline)
      {
        this->Inline.Open(element);
      }
      return;
    }
    if (element == "row")
    {
      this->OpenRow(Attribute(attributes, "r", false));
    }
    else if (element == "c" && this->InRow)
    {
      this->OpenCell(Attribute(attributes, "r", false), Attribute(attributes, "t", false));
    }
  }

  void Close(std::string_view element) override
  {
    if (!this->InData)
    {
      return;
    }
    if (this->InCell)
    {
      if (element == "c")
      {
        this->CloseCell();
      }
      else if (element == "v")
      {
        this->InValue = false;
      }
      else if (element == "f")
      {
        this->InFormula = false;
      }
      else if (element == "is")
      {
        this->InInline = false;
      }
      else if (this->InInline)
      {
        this->Inline.Close(element);
      }
      return;
    }
    if (element == "row" && this->InRow)
    {
      this->InRow = false;
      this->Sink.OnRowEnd(this->Row);
    }
    else if (element == "sheetData")
    {
      this->InData = false;
    }
  }

  void Characters(std::string_view text) override
  {
    if (this->InValue)
    {
      this->Value += text;
    }
    else if (this->InFormula)
    {
      this->FormulaText += text;
    }
    else if (this->InInline)
    {
      this->Inline.Characters(text);
    }
  }

private:
  [[noreturn]] void Fail(const std::string& what) const
  {
    throw Error(this->Source + ": sheet " + std::to_string(this->Sheet) + ", " + what);
  }

  void OpenRow(const XML_Char* reference)
  {
    std::size_t row = this->Row + 1;
    if (reference)
    {
      const std::string_view text(reference);
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), row);
      if (error != std::errc() || end != text.data() + text.size() || row == 0)
      {
        this->Fail("row " + Quote(text) + ": not a row number (after row " +
                   std::to_string(this->Row) + ")");
      }
    }
    if (row <= this->Row || row > MaxRows)
    {
      this->Fail("row " + std::to_string(row) +
                 (row > MaxRows ? ": beyond Excel's last row"
                                : ": out of order, after row " + std::to_string(this->Row)));
    }
    this->Row = row;
    this->Column = 0;
    this->InRow = true;
  }

  void OpenCell(const XML_Char* reference, const XML_Char* type)
  {
    std::size_t column = this->Column + 1;
    if (reference)
    {
      column = this->ParseReference(reference);
    }
    if (column <= this->Column || column > MaxColumns)
    {
      this->Fail(
        "cell " + (column > MaxColumns
                      ? Quote(reference ? reference : "") + ": beyond Excel's last column, XFD"
                      : CellName(column, this->Row) + ": out of order, after cell " +
                          CellName(this->Column, this->Row)));
    }
    this->Column = column;
    this->Type = type ? type : "n";
    this->InCell = true;
    this->HasValue = this->HasFormula = false;
    this->InValue = this->InFormula = this->InInline = false;
    this->Value.clear();
    this->FormulaText.clear();
    this->Inline.Reset();
  }

  // "C7" in row 7: the column, 1-based.
  std::size_t ParseReference(std::string_view reference) const
  {
    std::size_t column = 0;
    std::size_t at = 0;
    while (
      at < reference.size() && at < 4 && std::isalpha(static_cast<unsigned char>(reference[at])))
    {
      column = column * 26 + static_cast<std::size_t>(
                               std::toupper(static_cast<unsigned char>(reference[at])) - 'A' + 1);
      ++at;
    }
    std::size_t row = 0;
    const auto [end, error] =
      std::from_chars(reference.data() + at, reference.data() + reference.size(), row);
    if (column == 0 || error != std::errc() || end != reference.data() + reference.size())
    {
      this->Fail(
        "row " + std::to_string(this->Row) + ": " + Quote(reference) + " is not a cell reference");
    }
    if (row != this->Row)
    {
      this->Fail("cell " + Quote(reference) + " is inside row " + std::to_string(this->Row));
    }
    return column;
  }

  void CloseCell()
  {
    this->InCell = false;
    Cell cell;
    cell.Row = this->Row;
    cell.Column = this->Column;
    cell.Formula = this->FormulaText;
    const std::string& type = this->Type;
    if (type == "inlineStr")
    {
      cell.Kind = CellKind::Text;
      cell.Value = this->Inline.Text;
    }
    // A formula's text result may be an empty string; its other results are never empty.
    else if (this->HasFormula && (!this->HasValue || (this->Value.empty() && type != "str")))
    {
      cell.Kind = CellKind::Unsaved;
    }
    else if (this->Value.empty())
    {
      cell.Kind = type == "str" ? CellKind::Text : CellKind::Empty;
    }
    else if (type == "n")
    {
      cell.Kind = CellKind::Number;
      cell.Value = this->Value;
    }
    else if (type == "s")
    {
      cell.Kind = CellKind::Text;
      cell.Value = this->SharedString(cell);
    }
    else if (type == "str" || type == "d")
    {
      cell.Kind = CellKind::Text;
      cell.Value = this->Value;
    }
    else if (type == "b")
    {
      cell.Kind = CellKind::Boolean;
      cell.Value = this->Value;
    }
    else if (type == "e")
    {
      cell.Kind = CellKind::Error;
      cell.Value = this->Value;
    }
    else
    {
      CellPlace(this->Source, this->Sheet, cell.Column, cell.Row)
        .Fail(0, "unknown cell type " + Quote(type));
    }
    this->Sink.OnCell(cell);
  }

  std::string_view SharedString(const Cell& cell) const
  {
    std::size_t index = 0;
    const std::string_view text = TrimBlanks(this->Value);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
    const std::size_t count = this->Shared ? this->Shared->size() : 0;
    if (error != std::errc() || end != text.data() + text.size() || index >= count)
    {
      CellPlace(this->Source, this->Sheet, cell.Column, cell.Row)
        .Fail(0, "refers to the shared string " + Quote(this->Value) + ", but the workbook has " +
                   (count ? "only " + std::to_string(count) : std::string("none")));
    }
    return (*this->Shared)[index];
  }

  const std::string& Source;
  int Sheet;
  const std::vector<std::string>* Shared;
  SheetSink& Sink;
  bool InData = false;
  bool InRow = false;
  bool InCell = false;
  bool InValue = false;
  bool InFormula = false;
  bool InInline = false;
  bool HasValue = false;
  bool HasFormula = false;
  std::size_t Row = 0;
  std::size_t Column = 0;
  std::string Type;
  std::string Value;
  std::string FormulaText;
  StringItem Inline;
};

[[noreturn]] void RefuseCell(const CellPlace& place, const Cell& cell)
{
  if (cell.Kind == CellKind::Error)
  {
    place.Fail(0, "holds the error " + Quote(cell.Value));
  }
  place.Fail(0, "a formula without a saved value" +
                  (cell.Formula.empty() ? std::string() : " (=" + std::string(cell.Formula) + ")") +
                  ": open and save the file in Excel or LibreOffice, which compute and save it, or "
                  "replace the formula by its value");
}

// ---------------------------------------------------------------------------------------
// Sheet 1: the table.

class TableSheet : public SheetSink
{
public:
  TableSheet(JointTable& table, const std::string& source)
    : Table(table)
    , Source(source)
  {
  }

  void OnCell(const Cell& cell) override
  {
    const CellPlace place(this->Source, 1, cell.Column, cell.Row);
    if (cell.Kind == CellKind::Error || cell.Kind == CellKind::Unsaved)
    {
      RefuseCell(place, cell);
    }
    const std::string_view text = TrimBlanks(cell.Value);
    if (cell.Kind == CellKind::Empty || text.empty())
    {
      return; // a missing sample in a pose, nothing in the header
    }
    if (this->Stage == Seeking)
    {
      this->Stage = Header;
      this->HeaderRow = cell.Row;
    }
    if (this->Stage == Header)
    {
      if (cell.Kind != CellKind::Text)
      {
        place.Fail(0, "expected a column name in the header, found " +
                        std::string(cell.Kind == CellKind::Boolean ? "a boolean" : "the number") +
                        " " + Quote(text));
      }
      if (this->Names.size() < cell.Column)
      {
        this->Names.resize(cell.Column);
      }
      this->Names[cell.Column - 1] = std::string(text);
      return;
    }
    const std::size_t width = 1 + 3 * this->Table.Joints();
    if (cell.Column > width)
    {
      place.Fail(0, "a value beyond the header's last column, " + ColumnLetters(width) + " (" +
                      Quote(text) + ")");
    }
    if (cell.Kind == CellKind::Boolean)
    {
      place.Fail(0, this->ColumnTitle(cell.Column) + ": a boolean is not a number");
    }
    const auto describe = [this, &cell] { return this->ColumnTitle(cell.Column); };
    if (cell.Column == 1)
    {
      this->Time = detail::ParseTimestamp(place, text, describe, this->Table.Times);
      this->TimeRead = true;
    }
    else
    {
      this->Row[cell.Column - 2] = detail::ParseCoordinate(place, text, describe);
    }
    this->RowUsed = true;
  }

  void OnRowEnd(std::size_t row) override
  {
    if (this->Stage == Header)
    {
      this->ReadHeader();
      this->Stage = Poses;
      return;
    }
    if (this->Stage != Poses || !this->RowUsed)
    {
      return;
    }
    if (!this->TimeRead)
    {
      CellPlace(this->Source, 1, 1, row).Fail(0, "a pose without a timestamp");
    }
    this->Table.Times.push_back(this->Time);
    this->Table.Positions.insert(this->Table.Positions.end(), this->Row.begin(), this->Row.end());
    std::fill(this->Row.begin(), this->Row.end(), std::numeric_limits<double>::quiet_NaN());
    this->RowUsed = false;
    this->TimeRead = false;
  }

  void Finish() const
  {
    if (this->Stage == Seeking)
    {
      throw Error(this->Source + ": sheet 1 is empty: expected a header row 'Timestamp', "
                                 "'<Joint>_X', '<Joint>_Y', '<Joint>_Z', ... then a row per pose");
    }
    if (this->Table.Times.empty())
    {
      throw Error(this->Source + ": sheet 1: the header (row " + std::to_string(this->HeaderRow) +
                  ") is not followed by any pose");
    }
  }

private:
  std::string ColumnTitle(std::size_t column) const
  {
    if (column == 1)
    {
      return "Timestamp";
    }
    static const char* const axes[3] = { "_X", "_Y", "_Z" };
    return this->Table.JointNames[(column - 2) / 3] + axes[(column - 2) % 3];
  }

  void ReadHeader()
  {
    const std::size_t row = this->HeaderRow;
    const auto fail = [this, row](std::size_t column, const std::string& what)
    { CellPlace(this->Source, 1, column, row).Fail(0, what); };
    const std::vector<std::string>& names = this->Names;
    const std::string first = detail::Lower(names.empty() ? std::string() : names[0]);
    if (first != "timestamp" && first != "timestamps")
    {
      fail(
        1, "expected the header 'Timestamp', '<Joint>_X', '<Joint>_Y', '<Joint>_Z', ... found " +
             (names.empty() || names[0].empty() ? std::string("an empty cell") : Quote(names[0])));
    }
    if (names.size() == 1)
    {
      fail(1, "the header has a Timestamp column but no joint columns");
    }
    static const char* const axes[3] = { "X", "Y", "Z" };
    std::set<std::string, std::less<>> seen;
    for (std::size_t c = 1; c < names.size(); c += 3)
    {
      const auto [joint, axis] = detail::SplitAxisColumn(names[c]);
      if (axis != 0 || joint.empty())
      {
        fail(c + 1, "expected a '<Joint>_X' column, found " +
                      (names[c].empty() ? std::string("an empty cell") : Quote(names[c])));
      }
      for (int a = 1; a < 3; ++a)
      {
        const std::size_t column = c + static_cast<std::size_t>(a);
        const std::string expected = std::string(joint) + "_" + axes[a];
        if (column >= names.size())
        {
          fail(column + 1, "joint '" + std::string(joint) + "' has no " + axes[a] +
                             " column (expected '" + expected + "' here)");
        }
        const auto [otherJoint, otherAxis] = detail::SplitAxisColumn(names[column]);
        if (otherAxis != a || otherJoint != joint)
        {
          fail(column + 1,
            "expected '" + expected + "', found " +
              (names[column].empty() ? std::string("an empty cell") : Quote(names[column])));
        }
      }
      if (!seen.emplace(joint).second)
      {
        fail(c + 1, "joint '" + std::string(joint) + "' appears twice in the header");
      }
      this->Table.JointNames.emplace_back(joint);
    }
    this->Row.assign(3 * this->Table.Joints(), std::numeric_limits<double>::quiet_NaN());
    this->Names.clear();
  }

  enum StageKind
  {
    Seeking, // rows before the header, all empty
    Header,  // in the header row
    Poses
  };

  JointTable& Table;
  const std::string& Source;
  StageKind Stage = Seeking;
  std::size_t HeaderRow = 0;
  std::vector<std::string> Names;
  std::vector<double> Row;
  double Time = 0.0;
  bool TimeRead = false;
  bool RowUsed = false;
};

// ---------------------------------------------------------------------------------------
// Sheet 2: the metadata, read as openpyxl gives the toolbox its cells.

// An integer as Python's int() writes it back: no '+', no leading zeros, no "-0".
bool IntegerDigits(std::string_view text, std::string& digits)
{
  bool negative = false;
  if (!text.empty() && (text.front() == '-' || text.front() == '+'))
  {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text.empty() ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
  {
    return false;
  }
  const std::size_t first = std::min(text.find_first_not_of('0'), text.size() - 1);
  text.remove_prefix(first);
  digits = (negative && text != "0" ? "-" : "") + std::string(text);
  return true;
}

class MetadataSheet : public SheetSink
{
public:
  MetadataSheet(JointTable& table, const std::string& source)
    : Table(table)
    , Source(source)
  {
  }

  void OnCell(const Cell& cell) override
  {
    const CellPlace place(this->Source, 2, cell.Column, cell.Row);
    MetadataValue value;
    // openpyxl, loading a workbook as the toolbox does, gives a formula's text rather than
    // its value: how a string starting with '=' that the toolbox wrote reads back.
    if (!cell.Formula.empty())
    {
      value = MetadataValue::OfString("=" + std::string(cell.Formula));
    }
    else
    {
      switch (cell.Kind)
      {
        case CellKind::Empty:
          return;
        case CellKind::Error:
        case CellKind::Unsaved:
          RefuseCell(place, cell);
        case CellKind::Text:
          value = MetadataValue::OfString(std::string(cell.Value));
          break;
        case CellKind::Boolean:
          value = this->BooleanOf(place, TrimBlanks(cell.Value));
          break;
        case CellKind::Number:
          value = this->NumberOf(place, TrimBlanks(cell.Value));
          break;
      }
    }
    if (cell.Column == 1)
    {
      this->Key = std::move(value);
      this->HasKey = true;
      return;
    }
    if (this->Values.empty())
    {
      this->FirstValueColumn = cell.Column;
    }
    this->Values.push_back(std::move(value));
  }

  void OnRowEnd(std::size_t row) override
  {
    struct Reset
    {
      MetadataSheet& Sheet;
      ~Reset()
      {
        Sheet.HasKey = false;
        Sheet.Values.clear();
      }
    } reset{ *this };
    if (!this->HasKey)
    {
      if (!this->Values.empty())
      {
        this->Table.Warnings.push_back(this->Source + ": sheet 2, row " + std::to_string(row) +
                                       ": values without a key in column A are left out");
      }
      return;
    }
    const std::string key =
      this->Key.Type == MetadataValue::Kind::String ? this->Key.Text : PythonRepr(this->Key);
    // One value is itself; none or several a list, as the toolbox's read_xlsx makes them.
    MetadataValue value;
    if (this->Values.size() == 1)
    {
      value = std::move(this->Values[0]);
    }
    else
    {
      value.Type = MetadataValue::Kind::List;
      value.Items = std::move(this->Values);
    }
    const CellPlace place(this->Source, 2, this->FirstValueColumn, row);
    if (key == "processing_steps" && value.Type == MetadataValue::Kind::String)
    {
      value = ParseJsonValue(
        value.Text, this->Source + ": sheet 2, cell " + CellName(this->FirstValueColumn, row));
    }
    std::string text = MetadataText(value);
    if (IsLengthUnitKey(key))
    {
      const std::string unit =
        CanonicalLengthUnit(value.Type == MetadataValue::Kind::String ? value.Text : text);
      if (unit.empty())
      {
        place.Fail(0, "unknown length unit " + Quote(text) + " (expected m, cm or mm)");
      }
      this->Table.LengthUnit = unit;
    }
    if (!SetMetadata(this->Table, key, std::move(text)))
    {
      this->Table.Warnings.push_back(this->Source + ": sheet 2, row " + std::to_string(row) +
                                     ": the metadata key " + Quote(key) +
                                     " appears again; its later value is kept");
    }
  }

private:
  static MetadataValue BooleanOf(const CellPlace& place, std::string_view text)
  {
    if (text == "1" || text == "true")
    {
      return MetadataValue::OfBool(true);
    }
    if (text == "0" || text == "false")
    {
      return MetadataValue::OfBool(false);
    }
    place.Fail(0, Quote(text) + " is not a boolean");
  }

  // An int when the text has no fraction and no exponent, as openpyxl reads it.
  static MetadataValue NumberOf(const CellPlace& place, std::string_view text)
  {
    MetadataValue value;
    if (text.find_first_of(".eE") == std::string_view::npos && IntegerDigits(text, value.Integer))
    {
      value.Type = MetadataValue::Kind::Int;
      return value;
    }
    double number = 0.0;
    if (detail::ParseDouble(text, number) != detail::NumberText::Valid)
    {
      place.Fail(0, Quote(text) + " is not a number");
    }
    return MetadataValue::OfFloat(number);
  }

  JointTable& Table;
  const std::string& Source;
  MetadataValue Key;
  bool HasKey = false;
  std::vector<MetadataValue> Values;
  std::size_t FirstValueColumn = 2;
};

// ---------------------------------------------------------------------------------------
// Reading.

// The parts a relationships entry lists, empty when the entry is absent.
std::vector<Relationship> ReadRelationships(const Archive& archive, const std::string& entry)
{
  const zip_int64_t index = archive.Locate(entry);
  if (index < 0)
  {
    return {};
  }
  RelationshipsPart part;
  ParsePart(archive, index, entry, MaxPartBytes, part);
  return std::move(part.Found);
}

const Relationship* FindRelationship(
  const std::vector<Relationship>& relationships, std::string_view typeSuffix)
{
  for (const Relationship& relationship : relationships)
  {
    if (EndsWith(relationship.Type, typeSuffix))
    {
      return &relationship;
    }
  }
  return nullptr;
}

JointTable ReadXlsx(FormatInput& input)
{
  const Archive archive(input);
  // The package's relationships name the workbook part, xl/workbook.xml when they do not.
  std::string workbook = "xl/workbook.xml";
  const std::vector<Relationship> package = ReadRelationships(archive, "_rels/.rels");
  if (const Relationship* office = FindRelationship(package, "/officeDocument"))
  {
    workbook = ResolvePart("", office->Target);
  }
  const zip_int64_t workbookIndex = archive.Locate(workbook);
  if (workbookIndex < 0)
  {
    archive.Fail("not an xlsx workbook: the zip archive has no " + workbook);
  }
  WorkbookPart sheets;
  ParsePart(archive, workbookIndex, workbook, MaxPartBytes, sheets);
  if (sheets.Sheets.empty())
  {
    archive.Fail(workbook + ": the workbook has no sheet");
  }
  const std::string relationshipsEntry = RelationshipsOf(workbook);
  const std::vector<Relationship> relationships = ReadRelationships(archive, relationshipsEntry);
  if (relationships.empty())
  {
    archive.Fail("the workbook's relationships (" + relationshipsEntry +
                 "), which say where its sheets are, are missing");
  }
  auto sheetEntry = [&](std::size_t number) -> std::pair<std::string, zip_int64_t>
  {
    const SheetEntry& sheet = sheets.Sheets[number - 1];
    const std::string label = "sheet " + std::to_string(number) + " (" + Quote(sheet.Name) + ")";
    const auto found = std::find_if(relationships.begin(), relationships.end(),
      [&sheet](const Relationship& r) { return r.Id == sheet.RelationshipId; });
    if (found == relationships.end())
    {
      archive.Fail(label + ": " + relationshipsEntry + " does not say where it is (no " +
                   Quote(sheet.RelationshipId) + ")");
    }
    std::string entry = ResolvePart(workbook, found->Target);
    const zip_int64_t index = archive.Locate(entry);
    if (index < 0)
    {
      archive.Fail(label + ": its part " + entry + " is missing from the zip archive");
    }
    return { std::move(entry), index };
  };
  const auto [dataEntry, dataIndex] = sheetEntry(1);

  std::vector<std::string> shared;
  const Relationship* strings = FindRelationship(relationships, "/sharedStrings");
  const std::string stringsEntry =
    strings ? ResolvePart(workbook, strings->Target) : ResolvePart(workbook, "sharedStrings.xml");
  const zip_int64_t stringsIndex = archive.Locate(stringsEntry);
  if (stringsIndex >= 0)
  {
    SharedStringsPart part;
    ParsePart(archive, stringsIndex, stringsEntry, MaxPartBytes, part);
    shared = std::move(part.Strings);
  }

  JointTable table;
  table.Format = "xlsx";
  TableSheet data(table, archive.Source());
  WorksheetPart dataPart(archive.Source(), 1, &shared, data);
  ParsePart(archive, dataIndex, dataEntry, MaxSheetBytes, dataPart, input.GetProgress());
  data.Finish();
  if (sheets.Sheets.size() > 1)
  {
    const auto [metadataEntry, metadataIndex] = sheetEntry(2);
    MetadataSheet metadata(table, archive.Source());
    WorksheetPart metadataPart(archive.Source(), 2, &shared, metadata);
    ParsePart(archive, metadataIndex, metadataEntry, MaxPartBytes, metadataPart);
  }
  return table;
}

// A zip archive whose local headers, among the first bytes, include a part under xl/: a
// docx or an odt is a zip archive too. The headers are looked for by their signature,
// which also finds those after an entry whose size only its data descriptor gives.
bool ClaimsXlsx(std::string_view head)
{
  const std::string_view signature("PK\x03\x04", 4);
  if (head.substr(0, 4) != signature)
  {
    return false;
  }
  head = head.substr(0, std::size_t(1) << 20);
  for (std::size_t at = 0; at != std::string_view::npos && at + 30 <= head.size();
       at = head.find(signature, at + 4))
  {
    const auto byte = [&head, at](std::size_t offset)
    { return static_cast<std::size_t>(static_cast<unsigned char>(head[at + offset])); };
    const std::size_t nameLength = byte(26) | byte(27) << 8;
    const std::string_view name = head.substr(at + 30, nameLength);
    if (name.size() > 3 && name.substr(0, 3) == "xl/")
    {
      return true;
    }
  }
  return false;
}

// ---------------------------------------------------------------------------------------
// Writing.

// Why a text cannot be written in XML (not UTF-8, or a control character XML 1.0 cannot
// hold); empty when it can.
std::string XmlProblem(std::string_view text)
{
  for (std::size_t i = 0; i < text.size();)
  {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80)
    {
      if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r')
      {
        char hex[8];
        std::snprintf(hex, sizeof(hex), "0x%02x", byte);
        return std::string("holds the control character ") + hex + ", which XML cannot hold";
      }
      ++i;
      continue;
    }
    const std::size_t length = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC0 ? 2 : 0;
    if (length == 0 || byte > 0xF4 || i + length > text.size())
    {
      return "is not UTF-8 text";
    }
    std::uint32_t code = byte & (0x7F >> length);
    for (std::size_t k = 1; k < length; ++k)
    {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80)
      {
        return "is not UTF-8 text";
      }
      code = code << 6 | (next & 0x3F);
    }
    const std::uint32_t least = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF) || code == 0xFFFE ||
        code == 0xFFFF)
    {
      return "is not UTF-8 text XML can hold";
    }
    i += length;
  }
  return {};
}

void AppendEscaped(std::string& out, std::string_view text)
{
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\r':
        out += "&#13;"; // a bare one would read as a line feed
        break;
      default:
        out += c;
    }
  }
}

void AppendStringCell(std::string& out, const std::string& reference, std::string_view text)
{
  out += "<c r=\"" + reference + "\" t=\"inlineStr\"><is><t";
  if (!text.empty() && (TrimBlanks(text).size() != text.size()))
  {
    out += " xml:space=\"preserve\"";
  }
  out += '>';
  AppendEscaped(out, text);
  out += "</t></is></c>";
}

void AppendNumberCell(std::string& out, const std::string& reference, std::string_view number)
{
  out += "<c r=\"" + reference + "\"><v>";
  out += number;
  out += "</v></c>";
}

std::string ShortestText(double value)
{
  char buffer[ShortestNumberRoom];
  return std::string(buffer, WriteShortest(buffer, value));
}

// A float as a number cell that openpyxl reads back as a float, not an int: with a
// fraction or an exponent (5.0, not 5).
std::string FloatCellText(double value)
{
  std::string text = ShortestText(value);
  if (text.find_first_of(".e") == std::string::npos)
  {
    text += ".0";
  }
  return text;
}

// A scalar the toolbox gets back as the same value: a bool, an int, a finite float or a
// str. A non-finite float has no number cell; it is written as its text, and reads back
// as that text.
void AppendScalarCell(std::string& out, const std::string& reference, const MetadataValue& value)
{
  using Kind = MetadataValue::Kind;
  switch (value.Type)
  {
    case Kind::Bool:
      out += "<c r=\"" + reference + "\" t=\"b\"><v>" + (value.Boolean ? "1" : "0") + "</v></c>";
      break;
    case Kind::Int:
      AppendNumberCell(out, reference, value.Integer);
      break;
    case Kind::Float:
      if (std::isfinite(value.Number))
      {
        AppendNumberCell(out, reference, FloatCellText(value.Number));
      }
      else
      {
        AppendStringCell(out, reference, PythonRepr(value));
      }
      break;
    default:
      AppendStringCell(out, reference, value.Text);
  }
}

bool IsScalar(const MetadataValue& value)
{
  using Kind = MetadataValue::Kind;
  return value.Type == Kind::Bool || value.Type == Kind::Int || value.Type == Kind::Float ||
         value.Type == Kind::String;
}

const char* const XmlDeclaration =
  "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n";

// The metadata sheet: a row per key, in order, as the toolbox's write_xlsx lays them out.
// processing_steps, and any value a row of cells cannot hold (a dict, a nested list), is
// its JSON text; a list of scalars is a cell per item; None is the key alone, which reads
// back as an empty list, as it does in the toolbox.
std::string MetadataSheetXml(const JointTable& description, const std::string& path)
{
  std::string rows;
  std::size_t row = 0;
  std::size_t widest = 1;
  auto addRow = [&](const std::string& key, const MetadataValue& value)
  {
    if (key.empty())
    {
      throw Error(path + ": cannot write a metadata key that is empty");
    }
    const auto check = [&](std::string_view text, const char* part = "value")
    {
      const std::string problem = XmlProblem(text);
      if (!problem.empty())
      {
        throw Error(
          path + ": cannot write the metadata key " + Quote(key) + ": its " + part + " " + problem);
      }
    };
    check(key, "name");
    ++row;
    const std::string number = std::to_string(row);
    rows += "<row r=\"" + number + "\">";
    AppendStringCell(rows, "A" + number, key);
    using Kind = MetadataValue::Kind;
    const bool flatList =
      value.Type == Kind::List && std::all_of(value.Items.begin(), value.Items.end(), IsScalar);
    if (key == "processing_steps" || value.Type == Kind::Dict ||
        (value.Type == Kind::List && !flatList))
    {
      const std::string json = JsonText(value);
      check(json);
      AppendStringCell(rows, "B" + number, json);
      widest = std::max<std::size_t>(widest, 2);
    }
    else if (value.Type == Kind::List)
    {
      for (std::size_t i = 0; i < value.Items.size(); ++i)
      {
        if (value.Items[i].Type == Kind::String)
        {
          check(value.Items[i].Text);
        }
        AppendScalarCell(rows, CellName(i + 2, row), value.Items[i]);
      }
      widest = std::max(widest, value.Items.size() + 1);
      if (value.Items.size() + 1 > MaxColumns)
      {
        throw Error(path + ": cannot write the metadata key " + Quote(key) +
                    ": its list is longer than a row of a sheet");
      }
    }
    else if (value.Type != Kind::None)
    {
      if (value.Type == Kind::String)
      {
        check(value.Text);
      }
      AppendScalarCell(rows, "B" + number, value);
      widest = std::max<std::size_t>(widest, 2);
    }
    rows += "</row>";
  };
  bool unitWritten = false;
  for (const auto& [key, text] : description.Metadata)
  {
    // The length unit key says the recording's unit, whatever it said when read.
    const bool unitKey = IsLengthUnitKey(key);
    addRow(key, unitKey ? MetadataValue::OfString(description.LengthUnit) : MetadataValueOf(text));
    unitWritten = unitWritten || unitKey;
  }
  if (!unitWritten && description.LengthUnit != "m")
  {
    addRow("LengthUnit", MetadataValue::OfString(description.LengthUnit));
  }
  if (row == 0)
  {
    return {};
  }
  if (row > MaxRows)
  {
    throw Error(path + ": more metadata keys than the rows of a sheet");
  }
  return XmlDeclaration + std::string("<worksheet xmlns=\"") + SheetNamespace +
         "\"><dimension ref=\"A1:" + CellName(widest, row) + "\"/><sheetData>" + rows +
         "</sheetData></worksheet>";
}

// The bytes of the zip archive go to the AtomicFile as libzip writes them: appended, except
// each entry's local header, which libzip writes again once it knows the entry's size.
class ZipTarget
{
public:
  explicit ZipTarget(AtomicFile& file)
    : File(file)
  {
    LibZip().ErrorInit(&this->Failure);
  }
  ~ZipTarget() { LibZip().ErrorFini(&this->Failure); }
  ZipTarget(const ZipTarget&) = delete;
  ZipTarget& operator=(const ZipTarget&) = delete;

  static zip_int64_t Callback(void* self, void* data, zip_uint64_t length, zip_source_cmd_t command)
  {
    return static_cast<ZipTarget*>(self)->Run(data, length, command);
  }

  // What AtomicFile threw, if it did: the message that names the path and the reason.
  std::exception_ptr Thrown;

private:
  zip_int64_t Run(void* data, zip_uint64_t length, zip_source_cmd_t command)
  {
    switch (command)
    {
      case ZIP_SOURCE_SUPPORTS:
        return LibZip().SourceMakeCommandBitmap(ZIP_SOURCE_OPEN, ZIP_SOURCE_READ, ZIP_SOURCE_CLOSE,
          ZIP_SOURCE_STAT, ZIP_SOURCE_ERROR, ZIP_SOURCE_FREE, ZIP_SOURCE_SEEK, ZIP_SOURCE_TELL,
          ZIP_SOURCE_SUPPORTS, ZIP_SOURCE_BEGIN_WRITE, ZIP_SOURCE_COMMIT_WRITE,
          ZIP_SOURCE_ROLLBACK_WRITE, ZIP_SOURCE_WRITE, ZIP_SOURCE_SEEK_WRITE, ZIP_SOURCE_TELL_WRITE,
          ZIP_SOURCE_REMOVE, -1);
      case ZIP_SOURCE_STAT:
        // A new archive: libzip starts an empty one rather than reading this.
        LibZip().ErrorSet(&this->Failure, ZIP_ER_READ, ENOENT);
        return -1;
      case ZIP_SOURCE_ERROR:
        return LibZip().ErrorToData(&this->Failure, data, length);
      case ZIP_SOURCE_BEGIN_WRITE:
        this->Size = this->Position = 0;
        return 0;
      case ZIP_SOURCE_WRITE:
        return this->Write(static_cast<const char*>(data), length);
      case ZIP_SOURCE_SEEK_WRITE:
      {
        auto* seek = SourceArguments<zip_source_args_seek_t>(data, length, &this->Failure);
        if (!seek)
        {
          return -1;
        }
        const zip_int64_t base = seek->whence == SEEK_SET ? 0
                                 : seek->whence == SEEK_CUR
                                   ? static_cast<zip_int64_t>(this->Position)
                                   : static_cast<zip_int64_t>(this->Size);
        const zip_int64_t to = base + seek->offset;
        if (to < 0 || static_cast<zip_uint64_t>(to) > this->Size)
        {
          LibZip().ErrorSet(&this->Failure, ZIP_ER_INVAL, 0);
          return -1;
        }
        this->Position = static_cast<zip_uint64_t>(to);
        return 0;
      }
      case ZIP_SOURCE_TELL_WRITE:
        return static_cast<zip_int64_t>(this->Position);
      case ZIP_SOURCE_COMMIT_WRITE:   // the writer commits the file once libzip is done
      case ZIP_SOURCE_ROLLBACK_WRITE: // the AtomicFile is dropped by its owner
      case ZIP_SOURCE_REMOVE:
      case ZIP_SOURCE_FREE:
        return 0;
      default:
        LibZip().ErrorSet(&this->Failure, ZIP_ER_OPNOTSUPP, 0);
        return -1;
    }
  }

  zip_int64_t Write(const char* data, zip_uint64_t length)
  {
    try
    {
      const std::uint64_t overlap = std::min<std::uint64_t>(length, this->Size - this->Position);
      if (overlap > 0)
      {
        this->File.WriteAt(static_cast<std::size_t>(this->Position),
          std::string(data, static_cast<std::size_t>(overlap)));
      }
      if (length > overlap)
      {
        this->File.Pending().append(data + overlap, static_cast<std::size_t>(length - overlap));
        this->File.Wrote();
      }
    }
    catch (...)
    {
      this->Thrown = std::current_exception();
      LibZip().ErrorSet(&this->Failure, ZIP_ER_WRITE, 0);
      return -1;
    }
    this->Position += length;
    this->Size = std::max(this->Size, this->Position);
    return static_cast<zip_int64_t>(length);
  }

  AtomicFile& File;
  zip_error_t Failure;
  zip_uint64_t Size = 0;
  zip_uint64_t Position = 0;
};

class XlsxWriter : public RecordingWriter
{
public:
  XlsxWriter(const std::string& path, const JointTable& description)
    : Path(path)
    , Joints(description.Joints())
    , File(path)
  {
    LibZip(path + ": cannot write it");
    if (this->Joints == 0)
    {
      throw Error(path + ": a recording without joints has no table to write");
    }
    if (1 + 3 * this->Joints > MaxColumns)
    {
      throw Error(path + ": " + std::to_string(this->Joints) +
                  " joints need more columns than a sheet has (at most " +
                  std::to_string((MaxColumns - 1) / 3) + " joints)");
    }
    this->PerSecond = detail::PerSecondOfUnit(description.TimeUnit);
    this->HeaderXml = this->HeaderRowXml(description.JointNames);
    this->MetadataXml = MetadataSheetXml(description, path);
    this->Letters.reserve(1 + 3 * this->Joints);
    for (std::size_t c = 1; c <= 1 + 3 * this->Joints; ++c)
    {
      this->Letters.push_back(ColumnLetters(c));
    }
  }

  void WriteRow(double time, const double* coordinates, std::size_t count) override
  {
    const std::size_t pose = this->Times.size();
    if (count != 3 * this->Joints)
    {
      throw Error(this->Path + ": a pose of " + std::to_string(count) + " coordinates for " +
                  std::to_string(this->Joints) + " joints");
    }
    if (pose + 2 > MaxRows)
    {
      throw Error(this->Path + ": more poses than the rows of a sheet (at most " +
                  std::to_string(MaxRows - 1) + ")");
    }
    if (!std::isfinite(time))
    {
      throw Error(this->Path + ": pose " + std::to_string(pose + 1) + ": the timestamp " +
                  detail::Text(time) + " is not a number a cell holds");
    }
    for (std::size_t i = 0; i < count; ++i)
    {
      if (std::isinf(coordinates[i]))
      {
        throw Error(this->Path + ": pose " + std::to_string(pose + 1) + ": the coordinate " +
                    this->Names[i] + " is infinite");
      }
    }
    this->Times.push_back(detail::TimeInFileUnit(time, this->PerSecond));
    this->Coordinates.insert(this->Coordinates.end(), coordinates, coordinates + count);
  }

  void Commit() override
  {
    SheetSource sheet(*this);
    ZipTarget target(this->File);
    zip_error_t error;
    LibZip().ErrorInit(&error);
    zip_source_t* output = LibZip().SourceFunctionCreate(&ZipTarget::Callback, &target, &error);
    zip_t* archive =
      output ? LibZip().OpenFromSource(output, ZIP_CREATE | ZIP_TRUNCATE, &error) : nullptr;
    if (!archive)
    {
      const std::string reason = ZipErrorText(&error);
      LibZip().ErrorFini(&error);
      LibZip().SourceFree(output);
      throw Error(this->Path + ": cannot start the zip archive: " + reason);
    }
    LibZip().ErrorFini(&error);
    this->Parts.clear();
    try
    {
      this->AddParts(archive, sheet);
    }
    catch (...)
    {
      LibZip().Discard(archive);
      throw;
    }
    if (LibZip().Close(archive) != 0)
    {
      const std::string reason = LibZip().Strerror(archive);
      LibZip().Discard(archive);
      if (target.Thrown)
      {
        std::rethrow_exception(target.Thrown);
      }
      throw Error(this->Path + ": cannot write the workbook: " + reason);
    }
    this->File.Commit();
  }

private:
  // The table sheet's XML, made as libzip reads it: the rows are formatted a batch at a
  // time from the poses held, never held whole. Its size, which libzip wants first, is
  // found by formatting them once without keeping the text.
  class SheetSource
  {
  public:
    explicit SheetSource(const XlsxWriter& writer)
      : Writer(writer)
    {
      LibZip().ErrorInit(&this->Failure);
      this->Restart();
      while (this->Refill())
      {
        this->Size += this->Buffer.size();
      }
      this->Restart();
    }
    ~SheetSource() { LibZip().ErrorFini(&this->Failure); }
    SheetSource(const SheetSource&) = delete;
    SheetSource& operator=(const SheetSource&) = delete;

    static zip_int64_t Callback(
      void* self, void* data, zip_uint64_t length, zip_source_cmd_t command)
    {
      return static_cast<SheetSource*>(self)->Run(data, length, command);
    }

  private:
    zip_int64_t Run(void* data, zip_uint64_t length, zip_source_cmd_t command)
    {
      switch (command)
      {
        case ZIP_SOURCE_SUPPORTS:
          return LibZip().SourceMakeCommandBitmap(ZIP_SOURCE_OPEN, ZIP_SOURCE_READ,
            ZIP_SOURCE_CLOSE, ZIP_SOURCE_STAT, ZIP_SOURCE_ERROR, ZIP_SOURCE_FREE,
            ZIP_SOURCE_SUPPORTS, -1);
        case ZIP_SOURCE_OPEN:
          this->Restart();
          return 0;
        case ZIP_SOURCE_READ:
          return this->Read(static_cast<char*>(data), length);
        case ZIP_SOURCE_STAT:
        {
          auto* stat = SourceArguments<zip_stat_t>(data, length, &this->Failure);
          if (!stat)
          {
            return -1;
          }
          LibZip().StatInit(stat);
          stat->size = this->Size;
          stat->valid |= ZIP_STAT_SIZE;
          return sizeof(zip_stat_t);
        }
        case ZIP_SOURCE_ERROR:
          return LibZip().ErrorToData(&this->Failure, data, length);
        case ZIP_SOURCE_CLOSE:
        case ZIP_SOURCE_FREE:
          return 0;
        default:
          LibZip().ErrorSet(&this->Failure, ZIP_ER_OPNOTSUPP, 0);
          return -1;
      }
    }

    zip_int64_t Read(char* to, zip_uint64_t length)
    {
      try
      {
        zip_uint64_t done = 0;
        while (done < length)
        {
          if (this->Offset == this->Buffer.size() && !this->Refill())
          {
            break;
          }
          const std::size_t take = static_cast<std::size_t>(
            std::min<zip_uint64_t>(length - done, this->Buffer.size() - this->Offset));
          std::memcpy(to + done, this->Buffer.data() + this->Offset, take);
          this->Offset += take;
          done += take;
        }
        return static_cast<zip_int64_t>(done);
      }
      catch (...)
      {
        LibZip().ErrorSet(&this->Failure, ZIP_ER_MEMORY, 0);
        return -1;
      }
    }

    void Restart()
    {
      this->Stage = 0;
      this->NextPose = 0;
      this->Buffer.clear();
      this->Offset = 0;
    }

    // The next piece of the sheet's text into Buffer; false at its end.
    bool Refill()
    {
      const XlsxWriter& writer = this->Writer;
      this->Buffer.clear();
      this->Offset = 0;
      if (this->Stage == 0)
      {
        this->Buffer += XmlDeclaration;
        this->Buffer += "<worksheet xmlns=\"";
        this->Buffer += SheetNamespace;
        this->Buffer += "\"><dimension ref=\"A1:" + writer.Letters.back() +
                        std::to_string(writer.Times.size() + 1) + "\"/><sheetData>";
        this->Buffer += writer.HeaderXml;
        this->Stage = 1;
        return true;
      }
      if (this->Stage == 1)
      {
        while (this->NextPose < writer.Times.size() && this->Buffer.size() < ChunkBytes)
        {
          writer.AppendPoseRow(this->Buffer, this->NextPose++);
        }
        if (this->NextPose == writer.Times.size())
        {
          this->Buffer += "</sheetData></worksheet>";
          this->Stage = 2;
        }
        return true;
      }
      return false;
    }

    const XlsxWriter& Writer;
    zip_error_t Failure;
    zip_uint64_t Size = 0;
    int Stage = 0;
    std::size_t NextPose = 0;
    std::string Buffer;
    std::size_t Offset = 0;
  };

  std::string HeaderRowXml(const std::vector<std::string>& joints)
  {
    std::set<std::string, std::less<>> seen;
    std::string out = "<row r=\"1\">";
    AppendStringCell(out, "A1", "Timestamp");
    this->Names.clear();
    std::size_t column = 2;
    for (const std::string& joint : joints)
    {
      std::string problem = XmlProblem(joint);
      if (joint.empty())
      {
        problem = "is empty";
      }
      else if (TrimBlanks(joint).size() != joint.size())
      {
        problem = "starts or ends with a blank, which the header loses";
      }
      else if (!seen.insert(joint).second)
      {
        problem = "appears twice";
      }
      if (!problem.empty())
      {
        throw Error(
          this->Path + ": cannot write the joint name " + Quote(joint) + ": it " + problem);
      }
      for (const char* axis : { "_X", "_Y", "_Z" })
      {
        this->Names.push_back(joint + axis);
        AppendStringCell(out, ColumnLetters(column++) + "1", this->Names.back());
      }
    }
    return out + "</row>";
  }

  void AppendPoseRow(std::string& out, std::size_t pose) const
  {
    const std::size_t count = 3 * this->Joints;
    char number[32];
    const char* const numberEnd = std::to_chars(number, number + sizeof(number), pose + 2).ptr;
    const std::string_view row(number, static_cast<std::size_t>(numberEnd - number));
    out += "<row r=\"";
    out += row;
    out += "\">";
    const double* coordinates = this->Coordinates.data() + pose * count;
    char value[ShortestNumberRoom];
    for (std::size_t c = 0; c <= count; ++c)
    {
      const double v = c == 0 ? this->Times[pose] : coordinates[c - 1];
      out += "<c r=\"";
      out += this->Letters[c];
      out += row;
      if (std::isnan(v))
      {
        out += "\" t=\"inlineStr\"><is><t>nan</t></is></c>";
        continue;
      }
      out += "\"><v>";
      if (v == 0.0 && std::signbit(v))
      {
        out += "-0.0"; // "-0" is the int 0 to openpyxl, which loses the sign
      }
      else
      {
        out.append(value, WriteShortest(value, v));
      }
      out += "</v></c>";
    }
    out += "</row>";
  }

  void AddPart(zip_t* archive, const char* name, const std::string& text)
  {
    zip_source_t* source = LibZip().SourceBuffer(archive, text.data(), text.size(), 0);
    this->AddSource(archive, name, source);
  }

  void AddSource(zip_t* archive, const char* name, zip_source_t* source)
  {
    const zip_int64_t index =
      source ? LibZip().FileAdd(archive, name, source, ZIP_FL_ENC_UTF_8) : -1;
    if (index < 0)
    {
      const std::string reason = LibZip().Strerror(archive);
      LibZip().SourceFree(source);
      throw Error(this->Path + ": cannot add " + name + " to the workbook: " + reason);
    }
    // Level 1: a sheet of numbers comes out an eighth larger than at zlib's default level
    // (openpyxl's), written in less than half the time.
    LibZip().SetFileCompression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 1);
    // A fixed date on every part (2000-01-01, local time, as zip keeps it), so that the
    // same recording always gives the same bytes: libzip stamps the time of writing.
    std::tm date{};
    date.tm_year = 100;
    date.tm_mday = 1;
    date.tm_isdst = -1;
    LibZip().FileSetMtime(archive, static_cast<zip_uint64_t>(index), std::mktime(&date), 0);
  }

  void AddParts(zip_t* archive, SheetSource& sheet)
  {
    const bool metadata = !this->MetadataXml.empty();
    const std::string main = "application/vnd.openxmlformats-officedocument.spreadsheetml.";
    std::string types = XmlDeclaration;
    types += "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">"
             "<Default Extension=\"rels\" "
             "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>"
             "<Default Extension=\"xml\" ContentType=\"application/xml\"/>"
             "<Override PartName=\"/xl/workbook.xml\" ContentType=\"" +
             main + "sheet.main+xml\"/><Override PartName=\"/xl/styles.xml\" ContentType=\"" +
             main +
             "styles+xml\"/><Override PartName=\"/xl/worksheets/sheet1.xml\" ContentType=\"" +
             main + "worksheet+xml\"/>";
    if (metadata)
    {
      types += "<Override PartName=\"/xl/worksheets/sheet2.xml\" ContentType=\"" + main +
               "worksheet+xml\"/>";
    }
    types += "</Types>";
    std::string package = XmlDeclaration;
    package +=
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
      "<Relationship Id=\"rId1\" Type=\"" +
      std::string(RelationshipsNamespace) + "/officeDocument\" Target=\"xl/workbook.xml\"/>" +
      "</Relationships>";
    // The sheets' names are the toolbox's: its write_xlsx leaves the first "Sheet".
    std::string workbook = XmlDeclaration;
    workbook += "<workbook xmlns=\"" + std::string(SheetNamespace) + "\" xmlns:r=\"" +
                RelationshipsNamespace +
                "\"><bookViews><workbookView/></bookViews><sheets>"
                "<sheet name=\"Sheet\" sheetId=\"1\" r:id=\"rId1\"/>" +
                (metadata ? "<sheet name=\"Metadata\" sheetId=\"2\" r:id=\"rId3\"/>" : "") +
                "</sheets></workbook>";
    std::string relationships = XmlDeclaration;
    relationships +=
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
      "<Relationship Id=\"rId1\" Type=\"" +
      std::string(RelationshipsNamespace) +
      "/worksheet\" Target=\"worksheets/sheet1.xml\"/><Relationship Id=\"rId2\" Type=\"" +
      RelationshipsNamespace + "/styles\" Target=\"styles.xml\"/>" +
      (metadata ? "<Relationship Id=\"rId3\" Type=\"" + std::string(RelationshipsNamespace) +
                    "/worksheet\" Target=\"worksheets/sheet2.xml\"/>"
                : std::string()) +
      "</Relationships>";
    // The smallest stylesheet Excel expects: one font, the two fills it reserves, one border
    // and the Normal style.
    std::string styles = XmlDeclaration;
    styles += "<styleSheet xmlns=\"" + std::string(SheetNamespace) +
              "\"><fonts count=\"1\"><font><sz val=\"11\"/><name val=\"Calibri\"/></font></fonts>"
              "<fills count=\"2\"><fill><patternFill patternType=\"none\"/></fill>"
              "<fill><patternFill patternType=\"gray125\"/></fill></fills>"
              "<borders count=\"1\"><border><left/><right/><top/><bottom/><diagonal/></border>"
              "</borders><cellStyleXfs count=\"1\"><xf numFmtId=\"0\" fontId=\"0\" fillId=\"0\" "
              "borderId=\"0\"/></cellStyleXfs><cellXfs count=\"1\"><xf numFmtId=\"0\" fontId=\"0\" "
              "fillId=\"0\" borderId=\"0\" xfId=\"0\"/></cellXfs><cellStyles count=\"1\">"
              "<cellStyle name=\"Normal\" xfId=\"0\" builtinId=\"0\"/></cellStyles></styleSheet>";
    this->Parts = { std::move(types), std::move(package), std::move(workbook),
      std::move(relationships), std::move(styles) };
    // [Content_Types].xml first, then the rest, as Excel orders them.
    this->AddPart(archive, "[Content_Types].xml", this->Parts[0]);
    this->AddPart(archive, "_rels/.rels", this->Parts[1]);
    this->AddPart(archive, "xl/workbook.xml", this->Parts[2]);
    this->AddPart(archive, "xl/_rels/workbook.xml.rels", this->Parts[3]);
    this->AddPart(archive, "xl/styles.xml", this->Parts[4]);
    zip_error_t error;
    LibZip().ErrorInit(&error);
    zip_source_t* source = LibZip().SourceFunctionCreate(&SheetSource::Callback, &sheet, &error);
    LibZip().ErrorFini(&error);
    this->AddSource(archive, "xl/worksheets/sheet1.xml", source);
    if (metadata)
    {
      this->AddPart(archive, "xl/worksheets/sheet2.xml", this->MetadataXml);
    }
  }

  std::string Path;
  std::size_t Joints;
  AtomicFile File;
  double PerSecond = 1.0;
  std::string HeaderXml;
  std::string MetadataXml;
  std::vector<std::string> Names;   // of the coordinate columns: Head_X, ...
  std::vector<std::string> Letters; // of every column: A, B, ...
  std::vector<double> Times;        // in the file's unit
  std::vector<double> Coordinates;
  std::vector<std::string> Parts; // the small parts' text, until libzip has written them
};

std::unique_ptr<RecordingWriter> OpenXlsxWriter(
  const std::string& path, const JointTable& description)
{
  return std::make_unique<XlsxWriter>(path, description);
}

} // namespace

const Format& XlsxFormat()
{
  static const Format format{ "xlsx", "Excel workbook (XLSX)", { "xlsx" }, &ClaimsXlsx, &ReadXlsx,
    { "xlsx" }, &OpenXlsxWriter };
  return format;
}
} // namespace jitter
