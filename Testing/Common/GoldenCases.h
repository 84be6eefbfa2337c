// SPDX-License-Identifier: BSD-3-Clause
// The reference cases of Testing/Data/Reference (cases.json), shared by the tests of every
// layer.
#ifndef GoldenCases_h
#define GoldenCases_h

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace jitter_testing
{

struct GoldenCase
{
  std::string Name;     // e.g. steady30_1_5_poses_default, from the expected file's name
  std::string Input;    // absolute path
  std::string Expected; // absolute path
  double VelocityThreshold = 0.0;
  double Window = 0.0;
  std::string WindowUnit; // poses, s, ms
  std::string Method;     // default, linear, cubic, pchip, akima, interp1d_<kind>
  std::size_t Jumps = 0;
  std::size_t Twitches = 0;
  std::size_t CorrectedPoints = 0;
  std::size_t Poses = 0;
  std::size_t Joints = 0;
};

// GoogleTest prints a parameter into the test's name: the case name, not its bytes.
inline void PrintTo(const GoldenCase& c, std::ostream* os)
{
  *os << c.Name;
}

// The case's name as a test name: letters, digits and underscores (nearest-up becomes
// nearest_up).
inline std::string TestName(const GoldenCase& c)
{
  std::string name = c.Name;
  for (char& ch : name)
  {
    const bool word =
      (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
    ch = word ? ch : '_';
  }
  return name;
}

// The folder of the golden files (compiled in; JITTER_GOLDEN_DIR in the environment wins).
std::string GoldenDirectory();

// Every case of cases.json and cases-interp1d.json, or only those whose method is `method`
// when it is not empty.
// Throws std::runtime_error when the file is missing or malformed.
std::vector<GoldenCase> LoadGoldenCases(const std::string& method = std::string());

// The same for INSTANTIATE_TEST_SUITE_P, which runs before main(): no case instead of an
// exception, so that the program starts, lists its tests, and ReferenceData.CasesAreReadable
// fails with the reason.
std::vector<GoldenCase> GoldenCasesOrNone(const std::string& method = std::string());

} // namespace jitter_testing

#endif
