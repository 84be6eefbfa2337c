// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing recordings in any format the formats library knows: the format is
// told by the content for reading, by the file name for writing.
#ifndef JitterFormatRegistry_h
#define JitterFormatRegistry_h

#include "Format.h"
#include "JointTable.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace jitter
{

// Every format, in the order their claims are tried.
const std::vector<const Format*>& Formats();

// The format that claims content starting with `head`, or null when none does.
const Format* FormatOfContent(std::string_view head);

// The format that writes files named like `path` (by extension, any case); the wide table
// for any other name.
const Format& FormatForWriting(const std::string& path);

// Parses a recording in any of the formats, told apart by the content:
// - wide tables: optional `key<sep>value` metadata lines, a header row
//   `Timestamp <Joint>_X <Joint>_Y <Joint>_Z ...` (or `<Joint> X`, `<Joint>.X`, any case),
//   then one row per pose; tab or comma separated (detected from the header);
// - Qualisys Track Manager TSV exports (starting with NO_OF_FRAMES; millimetres);
// - TRC files (starting with PathFileType; empty cells are missing samples).
// Content that no format claims is read as a wide table, whose errors say what is wrong.
// Throws jitter::Error naming `source` and the line for anything malformed; never returns
// a partial table. Non-fatal findings are in JointTable::Warnings.
JointTable ParseJointTable(std::string_view text, const std::string& source);

// Reads and parses a file; errors name the path. `progress`, when given, is told how far
// the reading is, and may stop it (jitter::Stopped, Progress.h).
JointTable ReadJointTableFile(const std::string& path, const Progress* progress = nullptr);

// Whether the file exists and some format claims its content.
bool CanReadJointTableFile(const std::string& path);

// Takes the table's timestamps, as the file has them, to seconds. `choice` is a name of
// TimeUnitTable (Units.h), or "auto": seconds where the format states them (Qualisys, TRC),
// else the reference toolbox's rule (DetectTimeUnit()). Sets TimeUnit to the unit taken.
// Throws jitter::Error naming `source` when the choice is unknown or the converted
// timestamps are not finite and strictly increasing.
void ConvertTimes(JointTable& table, const std::string& choice, const std::string& source);

// A writer of a recording in the format FormatForWriting() picks for `path`. Timestamps
// are given in seconds and written in `description.TimeUnit`.
std::unique_ptr<RecordingWriter> OpenRecordingWriter(
  const std::string& path, const JointTable& description);

// The whole table, streamed through OpenRecordingWriter().
void WriteJointTableFile(const std::string& path, const JointTable& table);

// The table as the text of a wide table (what ParseJointTable() reads back): metadata
// lines, the header, one row per pose. Every number is the shortest text that parses
// back to the same double.
std::string FormatJointTable(const JointTable& table, char delimiter);

// The separator of a wide table named `path`: ',' for .csv, '\t' otherwise.
char DelimiterForPath(const std::string& path);

} // namespace jitter

#endif
