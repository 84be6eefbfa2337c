// SPDX-License-Identifier: BSD-3-Clause
// Joint-table text: what is accepted, what is refused (and how the refusal reads), and
// that writing then reading gives back every double bit for bit.
#include "AtomicFile.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sys/stat.h>
#include <unistd.h>

namespace
{

using jitter::ParseJointTable;

// The message of the error ParseJointTable throws for `text`, or "" when it parses.
std::string ErrorOf(const std::string& text)
{
  try
  {
    ParseJointTable(text, "take.tsv");
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  return "";
}

const char* const TwoJoints = "Timestamp\tHead_X\tHead_Y\tHead_Z\tHand_X\tHand_Y\tHand_Z\n"
                              "0\t1\t2\t3\t4\t5\t6\n"
                              "0.5\t1.5\t2.5\t3.5\t4.5\t5.5\t6.5\n";

TEST(JointTable, ReadsATabSeparatedTable)
{
  const auto table = ParseJointTable(TwoJoints, "take.tsv");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "Head", "Hand" }));
  EXPECT_EQ(table.Times, (std::vector<double>{ 0, 0.5 }));
  EXPECT_EQ(
    table.Positions, (std::vector<double>{ 1, 2, 3, 4, 5, 6, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5 }));
  EXPECT_EQ(table.LengthUnit, "m");
  EXPECT_EQ(table.Delimiter, '\t');
}

TEST(JointTable, ReadsCommasCrlfAndAByteOrderMark)
{
  const auto table =
    ParseJointTable("\xEF\xBB\xBFTimestamp,A_X,A_Y,A_Z\r\n0,1,2,3\r\n1,4,5,6\r\n", "a.csv");
  EXPECT_EQ(table.JointNames, (std::vector<std::string>{ "A" }));
  EXPECT_EQ(table.Delimiter, ',');
  EXPECT_EQ(table.Positions, (std::vector<double>{ 1, 2, 3, 4, 5, 6 }));
}

TEST(JointTable, ReadsMetadataLinesAndTheLengthUnit)
{
  const auto table = ParseJointTable(
    "Name\tsubject 12\nLengthUnit\tcm\n\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n", "a.tsv");
  EXPECT_EQ(table.LengthUnit, "cm");
  // Every key in file order, the length unit's among them.
  ASSERT_EQ(table.Metadata.size(), 2u);
  EXPECT_EQ(table.Metadata[0].first, "Name");
  EXPECT_EQ(table.Metadata[0].second, "subject 12");
  EXPECT_EQ(table.Metadata[1], (std::pair<std::string, std::string>{ "LengthUnit", "cm" }));
  EXPECT_EQ(ParseJointTable("Length unit\tmillimetres\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n", "a")
              .LengthUnit,
    "mm");
}

TEST(JointTable, NanIsAcceptedAsAMissingValue)
{
  const auto table = ParseJointTable("Timestamp\tA_X\tA_Y\tA_Z\n0\tnan\t2\t3\n", "a");
  EXPECT_TRUE(std::isnan(table.Positions[0]));
}

TEST(JointTable, ErrorsNameTheFileAndTheLine)
{
  EXPECT_EQ(ErrorOf(""), "take.tsv: the file is empty");
  EXPECT_EQ(ErrorOf("\n  \n"), "take.tsv: the file is empty");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n"),
    "take.tsv: line 1: the header is not followed by any data row");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n1\t1\t2\n"),
    "take.tsv: line 3: expected 4 cells (Timestamp and 3 per joint), found 3");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\t4\n"),
    "take.tsv: line 2: expected 4 cells (Timestamp and 3 per joint), found more (a "
    "separator at the end of a line starts one more)");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\tabc\t3\n"),
    "take.tsv: line 2: column 3 (A_Y): 'abc' is not a number");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t\t3\n"),
    "take.tsv: line 2: column 3 (A_Y): empty cell is not a number (a missing sample is "
    "written NaN)");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\tinf\t3\n"),
    "take.tsv: line 2: column 3 (A_Y): 'inf' is infinite");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\n0\t1\t2\n"),
    "take.tsv: line 1: joint 'A' has no Z column (expected 'A_Z' as column 4)");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tB_Z\n0\t1\t2\t3\n"),
    "take.tsv: line 1: column 4: expected 'A_Z', found 'B_Z'");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\t4\t5\t6\n"),
    "take.tsv: line 1: joint 'A' appears twice in the header (column 5)");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n0\t1\t2\t3\n"),
    "take.tsv: line 3: timestamps must increase strictly, but 0 follows 0");
  EXPECT_EQ(ErrorOf("Timestamp\tA_X\tA_Y\tA_Z\n1\t1\t2\t3\n0.5\t1\t2\t3\n"),
    "take.tsv: line 3: timestamps must increase strictly, but 0.5 follows 1");
  EXPECT_EQ(ErrorOf("Timestamp\n0\n"),
    "take.tsv: line 1: the header has a Timestamp column but no joint columns");
  EXPECT_EQ(ErrorOf("LengthUnit\tfurlong\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n"),
    "take.tsv: line 1: unknown length unit 'furlong' (expected m, cm or mm)");
  EXPECT_EQ(ErrorOf("Time\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n")
              .rfind("take.tsv: line 1: expected the header row", 0),
    0u);
  EXPECT_EQ(
    ErrorOf("key\tvalue\n"), "take.tsv: line 1: no header row starting with 'Timestamp' was found");
  // Binary content no format claims: said to be none of the formats, not a bad header.
  EXPECT_EQ(ErrorOf(std::string("\x7f"
                                "ELF\x01\x02\x00\x00",
              8)),
    "take.tsv: not a recording the reader knows (a table, a Qualisys TSV, a TRC, a C3D, a "
    "JSON, an XLSX or a MAT file): it starts with binary data, '\\x7fELF\\x01\\x02\\x00\\x00'");
}

TEST(JointTable, WritingThenReadingGivesBackEveryBit)
{
  jitter::JointTable table;
  table.JointNames = { "Head", "Left Hand" };
  table.LengthUnit = "mm";
  table.Metadata = { { "Subject", "S01" } };
  table.Times = { 0.0, 0.1 + 0.2, 1.0 / 3.0 };
  const double tiny = std::numeric_limits<double>::denorm_min();
  table.Positions = { -0.0, 1e-300, tiny, 123456789.123456789, -1.0 / 7.0, 5e-324, 0.1, 0.2,
    0.30000000000000004, 1e300, -2.5, 3.141592653589793, std::nextafter(1.0, 2.0), 7, 8, -9, 1e-9,
    2.0 / 3.0 };
  for (const char delimiter : { '\t', ',' })
  {
    const std::string text = jitter::FormatJointTable(table, delimiter);
    const auto back = ParseJointTable(text, "round trip");
    EXPECT_EQ(back.JointNames, table.JointNames);
    EXPECT_EQ(back.LengthUnit, "mm");
    // The unit, not metres, is written after the other keys.
    EXPECT_EQ(back.Metadata, (std::vector<std::pair<std::string, std::string>>{
                               { "Subject", "S01" }, { "LengthUnit", "mm" } }));
    ASSERT_EQ(back.Times.size(), table.Times.size());
    EXPECT_EQ(
      0, std::memcmp(back.Times.data(), table.Times.data(), sizeof(double) * table.Times.size()));
    ASSERT_EQ(back.Positions.size(), table.Positions.size());
    EXPECT_EQ(0, std::memcmp(back.Positions.data(), table.Positions.data(),
                   sizeof(double) * table.Positions.size()));
  }
}

TEST(JointTable, ShortestTextIsWritten)
{
  jitter::JointTable table;
  table.JointNames = { "A" };
  table.Times = { 0.1 };
  table.Positions = { 0.5, 1e-05, 2 };
  EXPECT_EQ(
    jitter::FormatJointTable(table, '\t'), "Timestamp\tA_X\tA_Y\tA_Z\n0.1\t0.5\t1e-05\t2\n");
}

class AtomicWrite : public ::testing::Test
{
protected:
  const jitter_testing::TemporaryFolder Folder;
  const std::string Directory = Folder.Path;
};

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_F(AtomicWrite, ReplacesTheFileAndLeavesNothingElse)
{
  const std::string path = Directory + "/out.tsv";
  jitter::WriteFileAtomically(path, "first\n");
  jitter::WriteFileAtomically(path, "second\n");
  EXPECT_EQ(Slurp(path), "second\n");
  // Only the target remains in the folder: no temporary left behind.
  EXPECT_EQ(::rmdir(Directory.c_str()), -1);
  std::remove(path.c_str());
  EXPECT_EQ(::rmdir(Directory.c_str()), 0);
  ::mkdir(Directory.c_str(), 0700);
}

TEST_F(AtomicWrite, FailureNamesThePathAndTouchesNothing)
{
  const std::string missing = Directory + "/no/such/folder/out.tsv";
  try
  {
    jitter::WriteFileAtomically(missing, "data\n");
    ADD_FAILURE() << "writing into a missing folder succeeded";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what()).rfind(missing + ": cannot create", 0), 0u) << error.what();
  }
  try
  {
    jitter::WriteFileAtomically(Directory, "data\n");
    ADD_FAILURE() << "writing over a directory succeeded";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("is a directory"), std::string::npos);
  }
}

TEST_F(AtomicWrite, FilesAreReadInBlocksAcrossLineBoundaries)
{
  // More than a few 1 MiB blocks, with lines of every length, a header after more than a
  // block of blank lines and a byte-order mark: read from the file, the table is the one
  // parsed from memory.
  std::string text = "\xEF\xBB\xBF" + std::string(1500000, '\n') + "Subject\tlong\n";
  text += "Timestamp\tA_X\tA_Y\tA_Z\tB_X\tB_Y\tB_Z\n";
  for (int p = 0; p < 60000; ++p)
  {
    text += std::to_string(p) + "\t" + std::to_string(p * 0.001) + "\t" +
            std::string(static_cast<std::size_t>(p % 37), '0') + "1\t3\t4\t5\t" +
            std::to_string(p % 91) + (p % 5 == 0 ? "\r\n" : "\n");
  }
  const std::string path = Directory + "/out.tsv";
  jitter::WriteFileAtomically(path, text);
  const auto fromFile = jitter::ReadJointTableFile(path);
  const auto fromMemory = ParseJointTable(text, path);
  EXPECT_EQ(fromFile.Poses(), 60000u);
  EXPECT_EQ(fromFile.JointNames, fromMemory.JointNames);
  EXPECT_EQ(fromFile.Metadata, fromMemory.Metadata);
  EXPECT_EQ(fromFile.Times, fromMemory.Times);
  EXPECT_EQ(fromFile.Positions, fromMemory.Positions);
  // An error far into the file still names its line.
  jitter::WriteFileAtomically(path, text + "60000\t1\t2\n");
  try
  {
    jitter::ReadJointTableFile(path);
    ADD_FAILURE() << "a ragged last row was accepted";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what()),
      path + ": line 1560003: expected 7 cells (Timestamp and 3 per joint), found 3");
  }
}

TEST(JointTableFile, UnreadablePathsAreErrors)
{
  EXPECT_THROW(jitter::ReadJointTableFile("/nonexistent/take.tsv"), jitter::Error);
  // A folder is a recording of one pose per file: one without such files says so.
  const jitter_testing::TemporaryFolder empty;
  const std::string folder = empty.File("");
  try
  {
    jitter::ReadJointTableFile(folder);
    ADD_FAILURE() << "an empty folder was read";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what()), folder + ": no frames: no file named <name>_<index>.json "
                                                  "(or csv, tsv, txt, xlsx, mat) in the folder");
  }
}

TEST(JointTableFile, DelimiterFollowsTheExtension)
{
  EXPECT_EQ(jitter::DelimiterForPath("a.csv"), ',');
  EXPECT_EQ(jitter::DelimiterForPath("A.CSV"), ',');
  EXPECT_EQ(jitter::DelimiterForPath("a.tsv"), '\t');
  EXPECT_EQ(jitter::DelimiterForPath("a.txt"), '\t');
}

} // namespace
