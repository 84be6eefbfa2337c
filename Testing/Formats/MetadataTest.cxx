// SPDX-License-Identifier: BSD-3-Clause
// A recording's description in a wide table: every metadata key and value, in file order,
// read and written back as the reference toolbox reads and writes them.
#include "FileContents.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{

using Metadata = std::vector<std::pair<std::string, std::string>>;

const char* const Preamble = "Subject\tanna\n"
                             "Units\tmillimetres\n"
                             "Date recording\t2024-03-01 10:15:00.000\n"
                             "system\tkinect\n"
                             "processing_steps\t[{'processing_type': 'trim', 'start': 0.5}]\n";
const char* const Rows = "Timestamp\tHead_X\tHead_Y\tHead_Z\n0\t1\t2\t3\n0.1\t1\t2\t3\n";

// One joint at one pose, with `metadata`: what the tests of metadata lines write.
jitter::JointTable OnePose(const Metadata& metadata)
{
  jitter::JointTable table;
  table.JointNames = { "A" };
  table.Times = { 0.0 };
  table.Positions = { 1, 2, 3 };
  table.Metadata = metadata;
  return table;
}

TEST(Metadata, EveryKeyInFileOrder)
{
  const jitter::JointTable table = jitter::ParseJointTable(std::string(Preamble) + Rows, "a.tsv");
  EXPECT_EQ(table.LengthUnit, "mm");
  EXPECT_EQ(
    table.Metadata, (Metadata{ { "Subject", "anna" }, { "Units", "millimetres" },
                      { "Date recording", "2024-03-01 10:15:00.000" }, { "system", "kinect" },
                      { "processing_steps", "[{'processing_type': 'trim', 'start': 0.5}]" } }));
  EXPECT_TRUE(table.Warnings.empty());
}

TEST(Metadata, WrittenBackInOrderWithTheUnitAtItsPlace)
{
  const jitter::JointTable table = jitter::ParseJointTable(std::string(Preamble) + Rows, "a.tsv");
  const std::string text = jitter::FormatJointTable(table, '\t');
  // The unit's key keeps its place and says the unit the table is written in.
  EXPECT_EQ(text.substr(0, text.find("Timestamp")),
    "Subject\tanna\nUnits\tmm\nDate recording\t2024-03-01 10:15:00.000\nsystem\tkinect\n"
    "processing_steps\t[{'processing_type': 'trim', 'start': 0.5}]\n");
  const jitter::JointTable back = jitter::ParseJointTable(text, "b.tsv");
  Metadata expected = table.Metadata;
  expected[1].second = "mm";
  EXPECT_EQ(back.Metadata, expected);
}

TEST(Metadata, CommaSeparatedTablesUseTheirSeparatorAsTheToolboxDoes)
{
  const jitter::JointTable table = jitter::ParseJointTable(std::string(Preamble) + Rows, "a.tsv");
  const std::string text = jitter::FormatJointTable(table, ',');
  EXPECT_EQ(text.rfind("Subject,anna\nUnits,mm\n", 0), 0u) << text;
  EXPECT_NE(text.find("\nprocessing_steps,[{'processing_type': 'trim', 'start': 0.5}]\n"),
    std::string::npos)
    << text;
  // The list keeps its commas: the value is the rest of the line after the key.
  const jitter::JointTable back = jitter::ParseJointTable(text, "b.csv");
  EXPECT_EQ(back.Metadata[4].second, "[{'processing_type': 'trim', 'start': 0.5}]");
  EXPECT_EQ(back.Delimiter, ',');
}

TEST(Metadata, TheHeaderDecidesHowAMetadataLineIsSplit)
{
  // In a comma-separated table a ';' inside a value is text, and a tab-separated metadata
  // line is still read.
  const jitter::JointTable table = jitter::ParseJointTable(
    "Note,left; right\nSubject\tanna\nTimestamp,A_X,A_Y,A_Z\n0,1,2,3\n", "a.csv");
  EXPECT_EQ(table.Metadata, (Metadata{ { "Note", "left; right" }, { "Subject", "anna" } }));
}

TEST(Metadata, SeveralCellsOfATabTableBecomeCellsOfACommaTable)
{
  const jitter::JointTable table =
    jitter::ParseJointTable("Joints\tHead\tHand\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n", "a.tsv");
  EXPECT_EQ(table.Metadata, (Metadata{ { "Joints", "Head\tHand" } }));
  const std::string text = jitter::FormatJointTable(table, ';');
  EXPECT_EQ(text.rfind("Joints;Head;Hand\n", 0), 0u) << text;
}

TEST(Metadata, ACarriageReturnInsideALineIsText)
{
  const jitter::JointTable table =
    jitter::ParseJointTable("Note\ta\rb\r\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n", "a.tsv");
  EXPECT_EQ(table.Metadata, (Metadata{ { "Note", "a\rb" } }));
  EXPECT_EQ(jitter::ParseJointTable(jitter::FormatJointTable(table, '\t'), "b.tsv").Metadata,
    table.Metadata);
}

TEST(Metadata, AKeyMetAgainKeepsItsLaterValueAtItsFirstPlace)
{
  const jitter::JointTable table = jitter::ParseJointTable(
    "Subject\tanna\nsystem\tkinect\nSubject\tbob\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n", "a.tsv");
  EXPECT_EQ(table.Metadata, (Metadata{ { "Subject", "bob" }, { "system", "kinect" } }));
  ASSERT_EQ(table.Warnings.size(), 1u);
  EXPECT_EQ(table.Warnings[0], "a.tsv: line 3: the metadata key 'Subject' appears again; its "
                               "later value is kept");
}

TEST(Metadata, ATableInMetresWithoutAUnitKeyGetsNone)
{
  jitter::JointTable table = OnePose({ { "Subject", "anna" } });
  EXPECT_EQ(
    jitter::FormatJointTable(table, '\t'), "Subject\tanna\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n");
  table.LengthUnit = "cm";
  EXPECT_EQ(jitter::FormatJointTable(table, '\t'),
    "Subject\tanna\nLengthUnit\tcm\nTimestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n");
}

TEST(Metadata, WhatCannotBeReadBackIsRefusedAndNothingIsWritten)
{
  jitter_testing::TemporaryFolder folder;
  const std::string path = folder.File("out.csv");
  {
    std::ofstream existing(path);
    existing << "kept\n";
  }
  const std::pair<Metadata, std::string> cases[] = {
    { { { "Note", "two\nlines" } }, "cannot write the metadata key 'Note': it holds a line break" },
    { { { "Timestamp", "x" } },
      "cannot write the metadata key 'Timestamp': it would be read as the header" },
    { { { "0", "1\t2" } },
      "cannot write the metadata key '0': it would be read as a row of the table ('0,1,2')" },
    { { { "Note", "\"quoted\"" } }, "cannot write the metadata key 'Note': it would read back "
                                    "as the key 'Note' with the value 'quoted'" },
  };
  for (const auto& [metadata, message] : cases)
  {
    jitter::JointTable table = OnePose(metadata);
    try
    {
      jitter::WriteJointTableFile(path, table);
      ADD_FAILURE() << "wrote " << metadata[0].first;
    }
    catch (const jitter::Error& error)
    {
      EXPECT_EQ(std::string(error.what()), path + ": " + message);
    }
    EXPECT_EQ(jitter_testing::ReadFileBytes(path), "kept\n");
    EXPECT_EQ(folder.Entries(), 1u);
  }
}

// An empty key with an empty value is a line of its own in a comma-separated table, but a
// blank line, which the reader skips, in a tab-separated one.
TEST(Metadata, AnEmptyKeyAndValueAreRefusedOnlyWhereTheyWouldVanish)
{
  jitter::JointTable table = OnePose({ { "", "" } });
  EXPECT_EQ(
    jitter::ParseJointTable(jitter::FormatJointTable(table, ','), "csv").Metadata, table.Metadata);
  try
  {
    jitter::FormatJointTable(table, '\t');
    ADD_FAILURE() << "wrote a blank metadata line";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_STREQ(
      error.what(), "the table: cannot write the metadata key '': it and its value are empty");
  }
}

// A byte-order mark opening a file is dropped by the reader: a first key starting with one
// cannot be written first (a later one can).
TEST(Metadata, AFirstKeyStartingWithAByteOrderMarkIsRefused)
{
  jitter::JointTable table = OnePose({ { "\xEF\xBB\xBFNote", "x" } });
  try
  {
    jitter::FormatJointTable(table, '\t');
    ADD_FAILURE() << "written";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("starts with a byte-order mark"), std::string::npos)
      << error.what();
  }
  table.Metadata.insert(table.Metadata.begin(), { "Subject", "anna" });
  EXPECT_EQ(
    jitter::ParseJointTable(jitter::FormatJointTable(table, '\t'), "tsv").Metadata, table.Metadata);
}

// The first line tells the formats apart: a first key that another format would claim
// cannot be written first.
TEST(Metadata, AFirstKeyAnotherFormatWouldClaimIsRefused)
{
  const std::pair<std::string, std::string> cases[] = {
    { "PathFileType", "would make the file read as a TRC (OpenSim, Motion Analysis)" },
    { "NO_OF_FRAMES", "would make the file read as a " },
    { std::string("\x02P", 2), "starts with a control character" },
  };
  for (const auto& [key, message] : cases)
  {
    jitter::JointTable table = OnePose({ { key, "4" } });
    try
    {
      jitter::FormatJointTable(table, '\t');
      ADD_FAILURE() << "written: " << key;
    }
    catch (const jitter::Error& error)
    {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
    }
    // Later in the file it is only a key.
    table.Metadata.insert(table.Metadata.begin(), { "Subject", "anna" });
    EXPECT_EQ(jitter::ParseJointTable(jitter::FormatJointTable(table, '\t'), "tsv").Metadata,
      table.Metadata);
  }
}

// A workbook is told by a zip signature first and a part under xl/ among the first bytes:
// a key on a later line can complete what the first line began.
TEST(Metadata, ALaterKeyThatMakesTheHeaderAWorkbookIsRefused)
{
  const std::string zipStart("PK\x03\x04", 4);
  // A local header whose name, 30 bytes on, is a workbook part of 4 bytes.
  const std::string workbookPart =
    zipStart + std::string(22, '\0') + std::string("\x04\x00\0\0", 4) + "xl/s";
  jitter::JointTable table = OnePose({ { zipStart + "Subject", "anna" }, { "Trial", "2" } });
  EXPECT_EQ(
    jitter::ParseJointTable(jitter::FormatJointTable(table, '\t'), "tsv").Metadata, table.Metadata);

  table.Metadata.push_back({ "Session " + workbookPart, "3" });
  try
  {
    jitter::FormatJointTable(table, '\t');
    ADD_FAILURE() << "written";
  }
  catch (const jitter::Error& error)
  {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("the table: cannot write the metadata key 'Session PK", 0), 0u)
      << message;
    EXPECT_NE(
      message.find("it would make the file read as an Excel workbook (XLSX)"), std::string::npos)
      << message;
  }
  // Without the signature that opens the file, the same line is only a key.
  table.Metadata.front().first = "Subject";
  EXPECT_EQ(
    jitter::ParseJointTable(jitter::FormatJointTable(table, '\t'), "tsv").Metadata, table.Metadata);
}

// Joint names a header cannot give back, as C3D labels may be, are refused by name.
TEST(WideTableWriter, AJointNameTheHeaderCannotGiveBackIsRefused)
{
  const std::pair<std::string, std::string> cases[] = {
    { "L,ASI", "cannot write the joint name 'L,ASI' in a table header separated by ','" },
    { "L\nASI", "cannot write the joint name 'L\\x0aASI' in a table header separated by ','" },
    { " RASI", "cannot write the joint name ' RASI' in a table header: it would read back as "
               "'RASI'" },
  };
  for (const auto& [joint, message] : cases)
  {
    jitter::JointTable table;
    table.JointNames = { "Head", joint };
    table.Times = { 0.0 };
    table.Positions = { 1, 2, 3, 4, 5, 6 };
    try
    {
      jitter::FormatJointTable(table, ',');
      ADD_FAILURE() << "wrote " << joint;
    }
    catch (const jitter::Error& error)
    {
      EXPECT_EQ(std::string(error.what()).rfind("the table: " + message, 0), 0u) << error.what();
    }
  }
  // In a tab-separated table a comma is only a character.
  jitter::JointTable table;
  table.JointNames = { "L,ASI" };
  table.Times = { 0.0 };
  table.Positions = { 1, 2, 3 };
  EXPECT_EQ(jitter::ParseJointTable(jitter::FormatJointTable(table, '\t'), "tsv").JointNames,
    table.JointNames);
}

} // namespace
