// SPDX-License-Identifier: BSD-3-Clause
// What every file format of the formats library provides, in one small interface: whether
// some content looks like it, how to read it into a JointTable and, for the formats that
// can be written, how to write one. Each format is one source file defining one Format;
// FormatRegistry.cxx lists them. Documentation/Architecture.md says how to add one.
#ifndef JitterFormat_h
#define JitterFormat_h

#include "JointTable.h"
#include "TableText.h"

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace jitter
{

// What a recording is read from: text in memory, or a file read as it is consumed.
class FormatInput
{
public:
  // Text in memory, called `name` in messages.
  FormatInput(std::string_view content, const std::string& name);
  // A file; throws jitter::Error naming it when it is a folder or cannot be opened.
  explicit FormatInput(const std::string& path);
  ~FormatInput();
  FormatInput(const FormatInput&) = delete;
  FormatInput& operator=(const FormatInput&) = delete;

  // The path or the name given, for messages.
  const std::string& Name() const { return this->Source; }
  // The file's path; empty for text in memory. For formats read by a library that opens
  // the file itself.
  const std::string& Path() const { return this->FilePath; }
  // The first bytes of the content, not consumed: all of it in memory, at least the first
  // megabyte of a file (a UTF-8 byte-order mark dropped).
  std::string_view Head() const { return this->Lines->Head(); }
  // The content as lines, for the text formats.
  detail::TableText& Text() { return *this->Lines; }
  // Who is told how far the reading is: the text formats report the bytes read through
  // Text(), the others report their own way. Null for none.
  void SetProgress(const Progress* progress);
  const Progress* GetProgress() const { return this->Reports; }

private:
  std::string Source;
  std::string FilePath;
  std::FILE* File = nullptr;
  std::unique_ptr<detail::TableText> Lines;
  const Progress* Reports = nullptr;
};

// Streams a recording into a file pose by pose, without holding its text. Nothing
// replaces the target before Commit(); a writer destroyed before that, or any failure,
// leaves whatever was at the target untouched. Failures throw jitter::Error naming the path.
class RecordingWriter
{
public:
  virtual ~RecordingWriter() = default;
  // One pose: its time and 3 coordinates per joint.
  virtual void WriteRow(double time, const double* coordinates, std::size_t count) = 0;
  // `rows` poses: pose i at times[i], its `count` coordinates from coordinates + i * stride.
  // The same file as WriteRow pose by pose; a format may format them in parallel.
  virtual void WriteRows(const double* times, const double* coordinates, std::size_t rows,
    std::size_t stride, std::size_t count)
  {
    for (std::size_t i = 0; i < rows; ++i)
    {
      this->WriteRow(times[i], coordinates + i * stride, count);
    }
  }
  // Kinect's tracking states of the next row, one per joint, before WriteRow gives it; the
  // formats that can hold them (JSON, frame folders) keep them, the others need not.
  virtual void AddTrackingStates(const TrackingState* states, std::size_t joints)
  {
    (void)states;
    (void)joints;
  }
  virtual void Commit() = 0;
};

struct Format
{
  const char* Name;        // what JointTable::Format says of a table read in this format
  const char* Description; // for file dialogs and messages
  std::vector<std::string> Extensions; // of the files it reads (lower case, no dot)
  // Whether content starting with `head` (FormatInput::Head) is in this format.
  bool (*Claims)(std::string_view head);
  // Reads the whole recording; throws jitter::Error naming the input and the line (or the
  // place) of anything malformed, never returning a partial table.
  JointTable (*Read)(FormatInput& input);
  // The extensions it writes (lower case, no dot) and how; none and null when read only.
  // `description` gives the joint names, the length unit and the metadata.
  std::vector<std::string> WriteExtensions;
  std::unique_ptr<RecordingWriter> (*OpenWriter)(
    const std::string& path, const JointTable& description);
};

// The formats, one source file each, registered in FormatRegistry.cxx.
const Format& WideTableFormat();   // WideTable.cxx
const Format& QualisysTsvFormat(); // QualisysTsv.cxx
const Format& TrcFormat();         // Trc.cxx
const Format& C3dFormat();         // C3d.cxx
const Format& ToolboxJsonFormat(); // ToolboxJson.cxx
const Format& XlsxFormat();        // Xlsx.cxx
const Format& MatFormat();         // Mat.cxx

namespace detail
{
// The first cell of the first line of `head` that is not blank, trimmed and in lower
// case: the signature most text exports start with.
std::string FirstKey(std::string_view head);
} // namespace detail

} // namespace jitter

#endif
