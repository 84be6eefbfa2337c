// SPDX-License-Identifier: BSD-3-Clause
#ifndef JointTableParser_h
#define JointTableParser_h

#include "JointTable.h"

#include <string>
#include <string_view>

namespace jitter
{

// Parses a recording in any of the formats the reader knows, told apart by the content:
// - wide tables: optional `key<sep>value` metadata lines, a header row
//   `Timestamp <Joint>_X <Joint>_Y <Joint>_Z ...` (or `<Joint> X`, `<Joint>.X`, any case),
//   then one row per pose; tab or comma separated (detected from the header);
// - Qualisys Track Manager TSV exports (starting with NO_OF_FRAMES; millimetres);
// - TRC files (starting with PathFileType; empty cells are missing samples).
// Throws jitter::Error naming `source` and the line for anything malformed; never returns
// a partial table. Non-fatal findings are in JointTable::Warnings.
JointTable ParseJointTable(std::string_view text, const std::string& source);

// Reads and parses a file; errors name the path.
JointTable ReadJointTableFile(const std::string& path);

} // namespace jitter

#endif
