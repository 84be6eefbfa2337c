// SPDX-License-Identifier: BSD-3-Clause
#ifndef JointTableParser_h
#define JointTableParser_h

#include "JointTable.h"

#include <string>
#include <string_view>

namespace jitter
{

// Parses a joint table: optional `key<sep>value` metadata lines, a header row
// `Timestamp <Joint>_X <Joint>_Y <Joint>_Z ...`, then one row per pose. The separator
// (tab or comma) is detected from the header. Throws jitter::Error naming `source` and the
// line for anything malformed; never returns a partial table.
JointTable ParseJointTable(std::string_view text, const std::string& source);

// Reads and parses a file; errors name the path.
JointTable ReadJointTableFile(const std::string& path);

// The whole content of a regular file; throws jitter::Error (naming the path and the
// system's reason) when it cannot be read.
std::string ReadWholeFile(const std::string& path);

} // namespace jitter

#endif
