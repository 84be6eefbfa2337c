// SPDX-License-Identifier: BSD-3-Clause
// The joint parameters file of jitter-correct --joint-parameters: a header naming the
// columns Joint, VelocityThreshold and Window (in any order, any letter case; either value
// column may be left out), tab or comma separated, then one row per joint. An empty value
// cell is the global value.
#ifndef JointParametersFile_h
#define JointParametersFile_h

#include <string>
#include <vector>

// {joint, threshold, window} per row, the values as written. Throws jitter::Error
// "<path>: line N: ..." for a file that cannot be read, a header without a Joint column,
// a row of another width, an empty joint name or a value that is not a number.
std::vector<std::vector<std::string>> ReadJointParametersFile(const std::string& path);

// The same, from text in memory called `name` in messages.
std::vector<std::vector<std::string>> ParseJointParameters(
  const std::string& text, const std::string& name);

#endif
