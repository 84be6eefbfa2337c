// SPDX-License-Identifier: BSD-3-Clause
#include "GoldenCases.h"

#include <json/json.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace jitter_testing
{

std::string GoldenDirectory()
{
  if (const char* fromEnvironment = std::getenv("JITTER_GOLDEN_DIR"))
  {
    return fromEnvironment;
  }
  return JITTER_GOLDEN_DIR;
}

namespace
{

// The cases of one file of the reference folder.
void LoadFile(const std::string& directory, const std::string& name, const std::string& method,
  std::vector<GoldenCase>& cases)
{
  const std::string path = directory + "/" + name;
  std::ifstream file(path);
  if (!file)
  {
    throw std::runtime_error("cannot open " + path);
  }
  Json::Value root;
  Json::CharReaderBuilder builder;
  std::string errors;
  if (!Json::parseFromStream(builder, file, &root, &errors) || !root.isArray())
  {
    throw std::runtime_error(path + ": not a JSON array of cases: " + errors);
  }
  for (const Json::Value& entry : root)
  {
    GoldenCase c;
    const std::string expected = entry["expected"].asString();
    const std::size_t slash = expected.find_last_of('/');
    const std::size_t dot = expected.find_last_of('.');
    c.Name = expected.substr(slash + 1, dot - slash - 1);
    c.Input = directory + "/" + entry["input"].asString();
    c.Expected = directory + "/" + expected;
    c.VelocityThreshold = entry["velocity_threshold"].asDouble();
    c.Window = entry["window"].asDouble();
    c.WindowUnit = entry["window_unit"].asString();
    c.Method = entry["method"].asString();
    c.Jumps = entry["jumps"].asUInt64();
    c.Twitches = entry["twitches"].asUInt64();
    c.CorrectedPoints = entry["corrected_points"].asUInt64();
    c.Poses = entry["poses"].asUInt64();
    c.Joints = entry["joints"].asUInt64();
    if (method.empty() || c.Method == method)
    {
      cases.push_back(c);
    }
  }
}

} // namespace

std::vector<GoldenCase> LoadGoldenCases(const std::string& method)
{
  const std::string directory = GoldenDirectory();
  std::vector<GoldenCase> cases;
  for (const char* name : { "cases.json", "cases-interp1d.json" })
  {
    LoadFile(directory, name, method, cases);
  }
  if (cases.empty())
  {
    throw std::runtime_error(directory + ": no case with method '" + method + "'");
  }
  return cases;
}

std::vector<GoldenCase> GoldenCasesOrNone(const std::string& method)
{
  try
  {
    return LoadGoldenCases(method);
  }
  catch (const std::exception&)
  {
    return {};
  }
}

} // namespace jitter_testing
