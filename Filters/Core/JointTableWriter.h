// SPDX-License-Identifier: BSD-3-Clause
#ifndef JointTableWriter_h
#define JointTableWriter_h

#include "JointTable.h"

#include <string>

namespace jitter
{

// The table as text in the format ParseJointTable() reads: metadata lines, the header,
// one row per pose. Every number is the shortest text that parses back to the same double.
std::string FormatJointTable(const JointTable& table, char delimiter);

// Writes the text to `path` atomically: into a temporary file beside it, flushed, then
// renamed over the target. On any failure the temporary is removed, whatever was at
// `path` is left untouched, and jitter::Error names the path and the reason.
void WriteFileAtomically(const std::string& path, const std::string& content);

// The separator a file name asks for: ',' for .csv, '\t' otherwise.
char DelimiterForPath(const std::string& path);

} // namespace jitter

#endif
