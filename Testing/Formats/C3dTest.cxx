// SPDX-License-Identifier: BSD-3-Clause
// The C3D format against files made by the tests' own recipe (C3dRecipe.h), whose
// expected values come from the recipe, not from the reader.
#include "C3dRecipe.h"
#include "FileContents.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <tuple>

namespace
{

using jitter_testing::C3dRecipe;
using jitter_testing::C3dSample;
using jitter_testing::MakeC3d;
using jitter_testing::ReadFileBytes;
using jitter_testing::StoredCoordinate;
using jitter_testing::WriteFileBytes;

// Values no two samples share, within what 16-bit steps of 0.1 mm hold.
C3dSample Trajectory(std::size_t frame, std::size_t point)
{
  const auto f = static_cast<double>(frame);
  const auto p = static_cast<double>(point);
  return { 100.0 * p + 0.5 * f + 0.125, -20.0 * p + 0.25 * f - 7.0, 3.0 + p + 0.75 * f, 2.0 };
}

C3dRecipe Basic(int processor, bool floats)
{
  C3dRecipe recipe;
  recipe.Processor = processor;
  recipe.FloatStorage = floats;
  recipe.Labels = { "LASI", "RASI", "LHEE" };
  recipe.Frames = 12;
  recipe.Rate = 120.0;
  recipe.AnalogChannels = 2;
  recipe.AnalogSamplesPerFrame = 3;
  recipe.Sample = Trajectory;
  recipe.Analog = [](std::size_t f, std::size_t v) { return static_cast<double>(f * 10 + v); };
  return recipe;
}

void ExpectRecipe(const jitter::JointTable& table, const C3dRecipe& recipe)
{
  ASSERT_EQ(table.JointNames, recipe.Labels);
  ASSERT_EQ(table.Poses(), recipe.Frames);
  EXPECT_EQ(table.Format, "c3d");
  EXPECT_TRUE(table.TimeUnitStated);
  EXPECT_EQ(table.LengthUnit, recipe.Units);
  for (std::size_t f = 0; f < recipe.Frames; ++f)
  {
    EXPECT_EQ(table.Times[f], static_cast<double>(recipe.FirstFrame - 1 + f) / recipe.Rate);
    for (std::size_t p = 0; p < recipe.Labels.size(); ++p)
    {
      const C3dSample s = recipe.Sample(f, p);
      const double* got = &table.Positions[(f * recipe.Labels.size() + p) * 3];
      if (s.Residual < 0)
      {
        EXPECT_TRUE(std::isnan(got[0]) && std::isnan(got[1]) && std::isnan(got[2]));
        continue;
      }
      EXPECT_EQ(got[0], StoredCoordinate(recipe, s.X)) << "frame " << f << " point " << p;
      EXPECT_EQ(got[1], StoredCoordinate(recipe, s.Y)) << "frame " << f << " point " << p;
      EXPECT_EQ(got[2], StoredCoordinate(recipe, s.Z)) << "frame " << f << " point " << p;
    }
  }
}

class C3dStorage : public ::testing::TestWithParam<std::tuple<int, bool>>
{
};

TEST_P(C3dStorage, ReadsEveryProcessorTypeAndStorage)
{
  const auto [processor, floats] = GetParam();
  const C3dRecipe recipe = Basic(processor, floats);
  const std::string bytes = MakeC3d(recipe);
  ExpectRecipe(jitter::ParseJointTable(bytes, "memory"), recipe);

  jitter_testing::TemporaryFolder folder;
  const std::string path = folder.File("walk.c3d");
  WriteFileBytes(path, bytes);
  const jitter::JointTable table = jitter::ReadJointTableFile(path);
  ExpectRecipe(table, recipe);
  EXPECT_EQ(table.SourceFile, path);
}

// A recording read and written unchanged is the same file, byte for byte: parameters,
// analog samples and what follows the frames included.
TEST_P(C3dStorage, AnUnchangedRecordingIsWrittenBackByteForByte)
{
  const auto [processor, floats] = GetParam();
  C3dRecipe recipe = Basic(processor, floats);
  recipe.Trailer = std::string(512, '\x5A');
  recipe.Sample = [](std::size_t f, std::size_t p)
  {
    C3dSample s = Trajectory(f, p);
    s.Residual = (f == 4 && p == 1) ? -1.0 : (f == 6 ? 0.0 : 3.0);
    return s;
  };
  jitter_testing::TemporaryFolder folder;
  const std::string in = folder.File("in.c3d");
  const std::string out = folder.File("out.c3d");
  WriteFileBytes(in, MakeC3d(recipe));
  jitter::WriteJointTableFile(out, jitter::ReadJointTableFile(in));
  EXPECT_EQ(ReadFileBytes(out), ReadFileBytes(in));
}

// Only the points that changed are new bytes: a new position with the residual word 0
// (processed), or an invalid sample (-1, zero coordinates) for one become missing.
TEST_P(C3dStorage, OnlyTheChangedSamplesChange)
{
  const auto [processor, floats] = GetParam();
  const C3dRecipe recipe = Basic(processor, floats);
  jitter_testing::TemporaryFolder folder;
  const std::string in = folder.File("in.c3d");
  const std::string out = folder.File("out.c3d");
  WriteFileBytes(in, MakeC3d(recipe));
  jitter::JointTable table = jitter::ReadJointTableFile(in);
  const std::size_t joints = table.Joints();
  double* moved = &table.Positions[(2 * joints + 1) * 3];
  moved[0] = 55.5;
  moved[1] = -66.25;
  moved[2] = 1234.0;
  double* lost = &table.Positions[(5 * joints + 0) * 3];
  lost[0] = lost[1] = lost[2] = std::nan("");
  jitter::WriteJointTableFile(out, table);

  const std::string before = ReadFileBytes(in);
  const std::string after = ReadFileBytes(out);
  ASSERT_EQ(after.size(), before.size());
  const std::size_t pointBytes = floats ? 16 : 8;
  const std::size_t data = jitter_testing::C3dDataOffset(recipe);
  const std::size_t frame = jitter_testing::C3dFrameBytes(recipe);
  const std::size_t movedAt = data + 2 * frame + 1 * pointBytes;
  const std::size_t lostAt = data + 5 * frame;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    const bool changed =
      (i >= movedAt && i < movedAt + pointBytes) || (i >= lostAt && i < lostAt + pointBytes);
    if (!changed && before[i] != after[i])
    {
      ADD_FAILURE() << "byte " << i << " changed";
      break;
    }
  }
  // The residual word of the moved sample is zero in every processor's numbers.
  const std::size_t word = pointBytes / 4;
  EXPECT_EQ(after.substr(movedAt + 3 * word, word), std::string(word, '\0'));
  // The lost one has zero coordinates.
  EXPECT_EQ(after.substr(lostAt, 3 * word), std::string(3 * word, '\0'));

  const jitter::JointTable back = jitter::ReadJointTableFile(out);
  C3dRecipe expected = recipe;
  expected.Sample = [&recipe](std::size_t f, std::size_t p)
  {
    if (f == 2 && p == 1)
    {
      return C3dSample{ 55.5, -66.25, 1234.0, 0.0 };
    }
    if (f == 5 && p == 0)
    {
      return C3dSample{ 0.0, 0.0, 0.0, -1.0 };
    }
    return recipe.Sample(f, p);
  };
  ExpectRecipe(back, expected);
}

std::string StorageName(const ::testing::TestParamInfo<std::tuple<int, bool>>& param)
{
  static const char* const processors[] = { "", "Intel", "Dec", "Mips" };
  return std::string(processors[std::get<0>(param.param)]) +
         (std::get<1>(param.param) ? "Float" : "Integer");
}

INSTANTIATE_TEST_SUITE_P(ProcessorsAndStorage, C3dStorage,
  ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Bool()), StorageName);

TEST(C3d, NegativeResidualIsMissingAndZeroResidualIsValid)
{
  for (const bool floats : { true, false })
  {
    C3dRecipe recipe = Basic(1, floats);
    recipe.Sample = [](std::size_t f, std::size_t p)
    {
      C3dSample s = Trajectory(f, p);
      s.Residual = (f == 3 && p == 1) ? -1.0 : (f == 4 && p == 0) ? 0.0 : 5.0;
      return s;
    };
    const jitter::JointTable table = jitter::ParseJointTable(MakeC3d(recipe), "memory");
    EXPECT_TRUE(std::isnan(table.Positions[(3 * 3 + 1) * 3]));
    EXPECT_EQ(table.Positions[(4 * 3 + 0) * 3], StoredCoordinate(recipe, Trajectory(4, 0).X));
    ExpectRecipe(table, recipe);
  }
}

TEST(C3d, MoreThan255LabelsContinueInLabels2AndGroupsMayComeLast)
{
  C3dRecipe recipe = Basic(1, true);
  recipe.Labels.clear();
  for (int i = 1; i <= 300; ++i)
  {
    recipe.Labels.push_back("M" + std::to_string(1000 + i));
  }
  recipe.Frames = 3;
  recipe.GroupsAfterParameters = true;
  ExpectRecipe(jitter::ParseJointTable(MakeC3d(recipe), "memory"), recipe);
}

TEST(C3d, LabelsBecomeUniquePrintableNames)
{
  C3dRecipe recipe = Basic(1, true);
  recipe.Labels = { "LASI", "", "LASI", "Point2", "RASI  ", "  L\tHEE" };
  const jitter::JointTable table = jitter::ParseJointTable(MakeC3d(recipe), "memory");
  const std::vector<std::string> expected = { "LASI", "Point2_2", "LASI_2", "Point2", "RASI",
    "L_HEE" };
  EXPECT_EQ(table.JointNames, expected);
}

TEST(C3d, MoreThan65535FramesComeFromTheTrialGroup)
{
  C3dRecipe recipe = Basic(1, true);
  recipe.Labels = { "A" };
  recipe.AnalogChannels = 0;
  recipe.Frames = 70000;
  recipe.FirstFrame = 3;
  recipe.TrialFrames = true;
  const jitter::JointTable table = jitter::ParseJointTable(MakeC3d(recipe), "memory");
  ASSERT_EQ(table.Poses(), 70000u);
  EXPECT_EQ(table.Times.back(), (2.0 + 69999.0) / 120.0);
  EXPECT_EQ(table.Positions[69999 * 3 + 2], StoredCoordinate(recipe, Trajectory(69999, 0).Z));
}

TEST(C3d, TheFirstFrameNumberOffsetsTheTimestamps)
{
  C3dRecipe recipe = Basic(3, false);
  recipe.FirstFrame = 101;
  const jitter::JointTable table = jitter::ParseJointTable(MakeC3d(recipe), "memory");
  EXPECT_EQ(table.Times.front(), 100.0 / 120.0);
  ExpectRecipe(table, recipe);
}

TEST(C3d, PointUnitsBecomeTheLengthUnit)
{
  for (const char* unit : { "m", "cm", "mm" })
  {
    C3dRecipe recipe = Basic(1, true);
    recipe.Units = unit;
    EXPECT_EQ(jitter::ParseJointTable(MakeC3d(recipe), "memory").LengthUnit, unit);
  }
  C3dRecipe recipe = Basic(1, true);
  recipe.Units.clear();
  EXPECT_EQ(jitter::ParseJointTable(MakeC3d(recipe), "memory").LengthUnit, "mm");
}

TEST(C3d, IsToldByItsContentNotItsName)
{
  jitter_testing::TemporaryFolder folder;
  const std::string path = folder.File("trial-07.dat");
  WriteFileBytes(path, MakeC3d(Basic(2, true)));
  EXPECT_TRUE(jitter::CanReadJointTableFile(path));
  EXPECT_EQ(jitter::ReadJointTableFile(path).Format, "c3d");
}

// The offset of the values of parameter `name` in a file made by the recipe (the name
// is unique in its parameter section).
std::size_t ValuesOf(const std::string& bytes, const std::string& name)
{
  const std::size_t at = bytes.find(name, 512);
  const auto dimensions = static_cast<unsigned char>(bytes[at + name.size() + 3]);
  return at + name.size() + 4 + dimensions;
}

void SetWord(std::string& bytes, std::size_t at, unsigned value)
{
  bytes[at] = static_cast<char>(value & 0xFF);
  bytes[at + 1] = static_cast<char>(value >> 8);
}

TEST(C3d, BadFilesGetOneClearErrorNamingTheFile)
{
  const std::string good = MakeC3d(Basic(1, false));
  struct Case
  {
    const char* What;
    std::string Bytes;
    const char* Message;
  };
  std::vector<Case> cases;
  cases.push_back({ "truncated data", good.substr(0, good.size() - 5),
    "the parameters give 12 frames, the data section holds 11: the file is truncated" });
  cases.push_back({ "truncated parameters", good.substr(0, 700),
    "the parameter section (bytes 512 to 1024) is past the end of the file (700 bytes): the file "
    "is truncated" });
  {
    std::string bytes = good;
    bytes[1] = 0x51;
    cases.push_back(
      { "wrong key", bytes, "the header's second byte is 0x51, not 0x50, the key of a C3D file" });
  }
  {
    std::string bytes = good;
    bytes[512 + 3] = 90;
    cases.push_back({ "processor", bytes, "the processor type byte (byte 4 of block 2) is 90" });
  }
  {
    std::string bytes = good;
    const std::size_t at = bytes.find("POINT", 512);
    SetWord(bytes, at + 5, 30000); // the group record's offset to the next record
    cases.push_back(
      { "offset outside", bytes, "the record of POINT points to its next record at byte" });
  }
  {
    std::string bytes = good;
    SetWord(bytes, ValuesOf(bytes, "DATA_START"), 60000);
    cases.push_back(
      { "data start", bytes, "POINT:DATA_START (block 60000) is past the end of the file" });
  }
  {
    C3dRecipe recipe = Basic(1, true);
    recipe.TrialFrames = true;
    std::string bytes = MakeC3d(recipe);
    const std::size_t at = ValuesOf(bytes, "ACTUAL_END_FIELD");
    SetWord(bytes, at, 0xFFFF);
    SetWord(bytes, at + 2, 0xFFFF);
    cases.push_back({ "billions of frames", bytes,
      "the parameters give 4294967295 frames, the data section holds 12: the file is truncated" });
  }
  {
    std::string bytes = good;
    SetWord(bytes, ValuesOf(bytes, "USED"), 65000); // POINT:USED comes first
    cases.push_back(
      { "many points", bytes, "the parameters give 12 frames, the data section holds 0" });
  }
  {
    C3dRecipe recipe = Basic(1, true);
    recipe.Points = 4;
    cases.push_back(
      { "short labels", MakeC3d(recipe), "POINT:LABELS names 3 of the 4 points (POINT:USED)" });
  }
  {
    C3dRecipe recipe = Basic(1, true);
    recipe.Units = "in";
    cases.push_back({ "units", MakeC3d(recipe),
      "POINT:UNITS is 'in', not a length unit (expected mm, cm or m)" });
  }
  {
    std::string bytes = good;
    const std::size_t at = bytes.find("RATE", 512);
    bytes[at + 6] = 3; // the element size of POINT:RATE
    cases.push_back({ "element size", bytes, "parameter RATE has the element size 3" });
  }
  {
    C3dRecipe recipe = Basic(1, true);
    recipe.Sample = [](std::size_t f, std::size_t p)
    {
      C3dSample s = Trajectory(f, p);
      s.Y = (f == 2 && p == 1) ? HUGE_VAL : s.Y;
      return s;
    };
    cases.push_back({ "infinite", MakeC3d(recipe), "the sample of 'RASI' at frame 3 is infinite" });
  }
  {
    std::string bytes = good;
    SetWord(bytes, ValuesOf(bytes, "USED"), 0);
    cases.push_back({ "no points", bytes, "the file has no 3D points (POINT:USED is 0)" });
  }
  jitter_testing::TemporaryFolder folder;
  for (const Case& c : cases)
  {
    const std::string path = folder.File("bad.c3d");
    WriteFileBytes(path, c.Bytes);
    try
    {
      jitter::ReadJointTableFile(path);
      ADD_FAILURE() << c.What << ": read";
    }
    catch (const jitter::Error& error)
    {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << c.What << ": " << message;
      EXPECT_NE(message.find(c.Message), std::string::npos) << c.What << ": " << message;
    }
  }
}

// A corrected value beyond what 16-bit steps of the file's scale hold is refused, with
// nothing written, rather than clipped.
TEST(C3d, AValueBeyondTheIntegerStorageIsRefused)
{
  jitter_testing::TemporaryFolder folder;
  const std::string in = folder.File("in.c3d");
  const std::string out = folder.File("out.c3d");
  WriteFileBytes(in, MakeC3d(Basic(1, false)));
  jitter::JointTable table = jitter::ReadJointTableFile(in);
  table.Positions[(3 * table.Joints() + 2) * 3 + 1] = 5000.0; // 50000 steps of 0.1 mm
  try
  {
    jitter::WriteJointTableFile(out, table);
    ADD_FAILURE() << "written";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_NE(std::string(error.what())
                .find(out + ": the sample of 'LHEE' at frame 4 (Y = 5000.000000 mm) does not fit "
                            "the file's 16-bit integers"),
      std::string::npos)
      << error.what();
  }
  EXPECT_EQ(folder.Entries(), 1u);
}

TEST(C3d, WritingOverASourceThatIsGoneOrDifferentIsRefused)
{
  jitter_testing::TemporaryFolder folder;
  const std::string in = folder.File("in.c3d");
  const std::string out = folder.File("out.c3d");
  WriteFileBytes(in, MakeC3d(Basic(1, true)));
  jitter::JointTable table = jitter::ReadJointTableFile(in);

  jitter::JointTable fewer = table;
  fewer.JointNames.pop_back();
  EXPECT_THROW(jitter::WriteJointTableFile(out, fewer), jitter::Error);

  std::remove(in.c_str());
  try
  {
    jitter::WriteJointTableFile(out, table);
    ADD_FAILURE() << "written";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what()), out +
                                           ": cannot carry over the C3D the recording was read "
                                           "from: " +
                                           in + ": cannot open: No such file or directory");
  }
  EXPECT_EQ(folder.Entries(), 0u);
}

jitter::JointTable SteadyTable(std::size_t poses, std::size_t joints, double rate, double start)
{
  jitter::JointTable table;
  for (std::size_t j = 0; j < joints; ++j)
  {
    table.JointNames.push_back("Joint" + std::to_string(j));
  }
  for (std::size_t p = 0; p < poses; ++p)
  {
    table.Times.push_back(start + static_cast<double>(p) / rate);
    for (std::size_t j = 0; j < joints; ++j)
    {
      table.Positions.push_back(0.001 * static_cast<double>(p) + static_cast<double>(j));
      table.Positions.push_back(-0.3 + 0.01 * static_cast<double>(j));
      table.Positions.push_back(1.0 / 3.0);
    }
  }
  return table;
}

// From a table: float storage, the names, the unit and the rate; the values as 32-bit
// reals; a missing sample invalid.
TEST(C3d, ATableBecomesANewC3d)
{
  jitter_testing::TemporaryFolder folder;
  const std::string out = folder.File("new.c3d");
  jitter::JointTable table = SteadyTable(50, 300, 120.0, 0.0);
  table.LengthUnit = "m";
  table.Positions[(7 * 300 + 299) * 3 + 1] = std::nan("");
  table.Metadata = { { "Subject", "anna" } };
  jitter::WriteJointTableFile(out, table);

  const std::string bytes = ReadFileBytes(out);
  EXPECT_EQ(bytes[0], 2);
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x50);
  EXPECT_EQ(static_cast<unsigned char>(bytes[512 + 3]), 84); // Intel
  const jitter::JointTable back = jitter::ReadJointTableFile(out);
  EXPECT_EQ(back.JointNames, table.JointNames);
  EXPECT_EQ(back.LengthUnit, "m");
  ASSERT_EQ(back.Poses(), 50u);
  for (std::size_t p = 0; p < 50; ++p)
  {
    EXPECT_EQ(back.Times[p], table.Times[p]);
  }
  for (std::size_t i = 0; i < table.Positions.size(); ++i)
  {
    const std::size_t sample = i / 3;
    if (sample == 7 * 300 + 299)
    {
      EXPECT_TRUE(std::isnan(back.Positions[i]));
      continue;
    }
    ASSERT_EQ(back.Positions[i], static_cast<double>(static_cast<float>(table.Positions[i]))) << i;
  }
  // Read and written again as a new file, it is the same file.
  jitter::JointTable anew = back;
  anew.SourceFile.clear();
  const std::string again = folder.File("again.c3d");
  jitter::WriteJointTableFile(again, anew);
  EXPECT_EQ(ReadFileBytes(again), bytes);
}

TEST(C3d, ANewC3dNumbersItsFramesFromTheFirstTimestamp)
{
  jitter_testing::TemporaryFolder folder;
  const std::string out = folder.File("late.c3d");
  const jitter::JointTable table = SteadyTable(70000, 1, 100.0, 2.5);
  jitter::WriteJointTableFile(out, table);
  const jitter::JointTable back = jitter::ReadJointTableFile(out);
  ASSERT_EQ(back.Poses(), 70000u);
  EXPECT_EQ(back.Times.front(), 250.0 / 100.0);
  EXPECT_NEAR(back.Times.back(), table.Times.back(), 1e-9);
}

TEST(C3d, WhatCannotBeANewC3dIsRefusedAndNothingIsWritten)
{
  jitter_testing::TemporaryFolder folder;
  const std::string out = folder.File("new.c3d");
  jitter::JointTable variable = SteadyTable(10, 2, 100.0, 0.0);
  variable.Times[6] += 0.002;
  jitter::JointTable one = SteadyTable(1, 2, 100.0, 0.0);
  jitter::JointTable offset = SteadyTable(10, 2, 100.0, 0.0031);
  const std::pair<jitter::JointTable, std::string> cases[] = {
    { variable, "the timestamps are not at one frame rate, as C3D keeps them (POINT:RATE): pose 7 "
                "is at 0.062000 s" },
    { one, "a C3D keeps time as a frame rate, which a recording of 1 pose does not give" },
    { offset, "the first pose is at 0.003100 s, not a whole number of frames from 0" },
  };
  for (const auto& [table, message] : cases)
  {
    try
    {
      jitter::WriteJointTableFile(out, table);
      ADD_FAILURE() << message;
    }
    catch (const jitter::Error& error)
    {
      EXPECT_NE(std::string(error.what()).find(out + ": " + message), std::string::npos)
        << error.what();
    }
    EXPECT_EQ(folder.Entries(), 0u);
  }
}

} // namespace
