// SPDX-License-Identifier: BSD-3-Clause
#ifndef JointTableWriter_h
#define JointTableWriter_h

#include "JointTable.h"

#include <memory>
#include <string>

namespace jitter
{

// The table as text in the format ParseJointTable() reads: metadata lines, the header,
// one row per pose. Every number is the shortest text that parses back to the same double.
std::string FormatJointTable(const JointTable& table, char delimiter);

// Writes a table to a file row by row, without holding its text: into a temporary file
// beside the target, which replaces the target only at Commit(), once flushed to disk. If
// the writer is destroyed before Commit(), or anything fails, the temporary is removed and
// whatever was at the target is left untouched. Failures throw jitter::Error naming the path.
class TableFileWriter
{
public:
  explicit TableFileWriter(const std::string& path);
  ~TableFileWriter();
  TableFileWriter(const TableFileWriter&) = delete;
  TableFileWriter& operator=(const TableFileWriter&) = delete;

  // Metadata lines (the length unit among them, unless "m") and the header row.
  void WriteHeader(const JointTable& description, char delimiter);
  // One pose: its time and 3 coordinates per joint.
  void WriteRow(double time, const double* coordinates, std::size_t count);
  // Raw text, for content that is already formatted.
  void WriteText(const std::string& text);
  void Commit();

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

// The whole table, streamed through a TableFileWriter; the separator follows the path.
void WriteJointTableFile(const std::string& path, const JointTable& table);

// Writes text to `path` atomically, as TableFileWriter does.
void WriteFileAtomically(const std::string& path, const std::string& content);

// The separator a file name asks for: ',' for .csv, '\t' otherwise.
char DelimiterForPath(const std::string& path);

} // namespace jitter

#endif
