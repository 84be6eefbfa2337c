// SPDX-License-Identifier: BSD-3-Clause
// The registry: which format claims which content, which one writes which name, and the
// properties every registered format must have.
#include "FormatRegistry.h"
#include "AtomicFile.h"
#include "JitterError.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace
{

std::string ClaimedBy(const std::string& head)
{
  const jitter::Format* format = jitter::FormatOfContent(head);
  return format ? format->Name : "none";
}

TEST(FormatRegistry, EveryFormatKeepsTheInterface)
{
  std::set<std::string> names;
  for (const jitter::Format* format : jitter::Formats())
  {
    ASSERT_NE(format, nullptr);
    EXPECT_TRUE(names.insert(format->Name).second) << format->Name << " is registered twice";
    EXPECT_NE(format->Claims, nullptr) << format->Name;
    EXPECT_NE(format->Read, nullptr) << format->Name;
    EXPECT_FALSE(format->Extensions.empty()) << format->Name;
    // A format writes exactly when it says which names it writes.
    EXPECT_EQ(format->OpenWriter != nullptr, !format->WriteExtensions.empty()) << format->Name;
    for (const std::string& extension : format->Extensions)
    {
      EXPECT_EQ(extension.find('.'), std::string::npos) << format->Name;
    }
  }
  EXPECT_EQ(names, (std::set<std::string>{ "table", "qtm", "trc", "c3d", "json", "xlsx", "mat" }));
}

TEST(FormatRegistry, ContentTellsTheFormat)
{
  EXPECT_EQ(ClaimedBy("PathFileType\t4\t(X/Y/Z)\ttake.trc\n"), "trc");
  EXPECT_EQ(ClaimedBy("\n  \r\npathfiletype,4\n"), "trc");
  EXPECT_EQ(ClaimedBy("NO_OF_FRAMES\t3\nNO_OF_MARKERS\t1\n"), "qtm");
  EXPECT_EQ(ClaimedBy("Timestamp\tHead_X\tHead_Y\tHead_Z\n0\t1\t2\t3\n"), "table");
  EXPECT_EQ(ClaimedBy("Subject\tanna\nLengthUnit\tmm\n timestamp,A_X,A_Y,A_Z\n"), "table");
  EXPECT_EQ(ClaimedBy("Time\tHead_X\n"), "none");
  EXPECT_EQ(ClaimedBy("hello, world\n"), "none");
  EXPECT_EQ(ClaimedBy(""), "none");
  // C3D: the parameter section's block, then the key 0x50; or a processor byte (84 to 86)
  // at the start of the parameter section, so that a wrong key is C3D's own error.
  EXPECT_EQ(ClaimedBy(std::string("\x02\x50", 2)), "c3d");
  std::string wrongKey(1024, '\0');
  wrongKey[0] = 2;
  wrongKey[1] = 0x51;
  wrongKey[512 + 3] = 85;
  EXPECT_EQ(ClaimedBy(wrongKey), "c3d");
  wrongKey[512 + 3] = 87;
  EXPECT_EQ(ClaimedBy(wrongKey), "none");
  EXPECT_EQ(ClaimedBy("2P"), "none");                     // text starting like a C3D's bytes
  EXPECT_EQ(ClaimedBy(std::string("\tPUVT", 5)), "none"); // a table's empty first key
}

TEST(FormatRegistry, UnclaimedContentGetsTheWideTablesReasons)
{
  try
  {
    jitter::ParseJointTable("hello\nworld\n", "note.txt");
    FAIL() << "parsed";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("note.txt"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("Timestamp"), std::string::npos) << error.what();
  }
  EXPECT_THROW(jitter::ParseJointTable(" \n\n", "blank.tsv"), jitter::Error);
}

TEST(FormatRegistry, NameTellsTheWriter)
{
  EXPECT_STREQ(jitter::FormatForWriting("out.tsv").Name, "table");
  EXPECT_STREQ(jitter::FormatForWriting("OUT.CSV").Name, "table");
  EXPECT_STREQ(jitter::FormatForWriting("dir.v2/out").Name, "table");
  // A format that is read only is never picked to write: a wide table is written instead.
  EXPECT_STREQ(jitter::FormatForWriting("take.trc").Name, "table");
  EXPECT_STREQ(jitter::FormatForWriting("Walk01.C3D").Name, "c3d");
  EXPECT_EQ(jitter::DelimiterForPath("take.trc"), '\t');
}

TEST(RecordingWriter, RowsAppearOnlyAtCommitAndReadBack)
{
  const jitter_testing::TemporaryFolder folder;
  jitter::JointTable description;
  description.JointNames = { "Head", "Hand" };
  description.LengthUnit = "cm";
  const std::string path = folder.File("out.csv");
  const double rows[2][6] = { { 1, 2, 3, 4, 5, 6 }, { 0.1, 0.2, 0.3, -4, 1e-300, 6.5 } };
  {
    auto writer = jitter::OpenRecordingWriter(path, description);
    writer->WriteRow(0.0, rows[0], 6);
    writer->WriteRow(0.5, rows[1], 6);
    EXPECT_FALSE(std::ifstream(path).good()); // nothing at the target before Commit()
  }
  EXPECT_EQ(folder.Entries(), 0u); // abandoned: the temporary file is gone too

  auto writer = jitter::OpenRecordingWriter(path, description);
  writer->WriteRow(0.0, rows[0], 6);
  writer->WriteRow(0.5, rows[1], 6);
  writer->Commit();
  EXPECT_EQ(folder.Entries(), 1u);
  const jitter::JointTable back = jitter::ReadJointTableFile(path);
  EXPECT_EQ(back.Format, "table");
  EXPECT_EQ(back.JointNames, description.JointNames);
  EXPECT_EQ(back.LengthUnit, "cm");
  EXPECT_EQ(back.Times, (std::vector<double>{ 0.0, 0.5 }));
  ASSERT_EQ(back.Positions.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i)
  {
    EXPECT_EQ(back.Positions[i], rows[i / 6][i % 6]) << i;
  }
}

TEST(RecordingWriter, RowsGivenInSlicesReadBackInOrder)
{
  // Slices of every size (a table's writer leaves the last batch of a slice writing while
  // the next is given), single rows in between, one slice of several batches; then the
  // same writer abandoned after many slices leaves nothing behind.
  const jitter_testing::TemporaryFolder folder;
  jitter::JointTable description;
  for (int j = 0; j < 30; ++j)
  {
    description.JointNames.push_back("J" + std::to_string(j));
  }
  const std::size_t count = 90;
  const std::size_t poses = 30000;
  std::vector<double> times(poses);
  std::vector<double> positions(poses * count);
  for (std::size_t p = 0; p < poses; ++p)
  {
    times[p] = 0.125 * static_cast<double>(p);
    for (std::size_t v = 0; v < count; ++v)
    {
      positions[p * count + v] = static_cast<double>((p * 31 + v * 7) % 4001) / 16.0 - 100.0;
    }
  }
  const std::string path = folder.File("slices.tsv");
  for (const bool commit : { false, true })
  {
    auto writer = jitter::OpenRecordingWriter(path, description);
    std::size_t done = 0;
    for (std::size_t slice = 1; done < poses; slice = slice * 3 + 1)
    {
      const std::size_t rows = std::min(poses - done, slice);
      writer->WriteRows(times.data() + done, positions.data() + done * count, rows, count, count);
      done += rows;
      if (done < poses)
      {
        writer->WriteRow(times[done], positions.data() + done * count, count);
        ++done;
      }
    }
    if (!commit)
    {
      writer.reset();
      EXPECT_EQ(folder.Entries(), 0u);
      continue;
    }
    writer->Commit();
  }
  const jitter::JointTable back = jitter::ReadJointTableFile(path);
  EXPECT_EQ(back.Times, times);
  EXPECT_TRUE(back.Positions == positions);
}

TEST(FormatRegistry, CanReadTellsTablesFromOtherFiles)
{
  const jitter_testing::TemporaryFolder folder;
  jitter::WriteFileAtomically(folder.File("bom.tsv"), "\xEF\xBB\xBFTimestamp\tA_X\tA_Y\tA_Z\n");
  jitter::WriteFileAtomically(folder.File("take.trc"), "PathFileType\t4\n");
  jitter::WriteFileAtomically(folder.File("notes.txt"), "nothing to see\n");
  EXPECT_TRUE(jitter::CanReadJointTableFile(folder.File("bom.tsv")));
  EXPECT_TRUE(jitter::CanReadJointTableFile(folder.File("take.trc")));
  EXPECT_FALSE(jitter::CanReadJointTableFile(folder.File("notes.txt")));
  EXPECT_FALSE(jitter::CanReadJointTableFile(folder.File("missing.tsv")));
  EXPECT_FALSE(jitter::CanReadJointTableFile(folder.Path)); // a folder
}

} // namespace

namespace
{

const char* const MillisecondTable = "Timestamp\tHead_X\tHead_Y\tHead_Z\n"
                                     "0\t1\t2\t3\n33\t1\t2\t3\n67\t1\t2\t3\n1001\t1\t2\t3\n";

TEST(TimeUnits, AutoReadsTheToolboxsUnitsAndTheWriterWritesThemBack)
{
  jitter::JointTable table = jitter::ParseJointTable(MillisecondTable, "take.tsv");
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 33.0, 67.0, 1001.0 })); // as in the file
  jitter::ConvertTimes(table, "auto", "take.tsv");
  EXPECT_EQ(table.TimeUnit, "ms");
  EXPECT_EQ(table.Times, (std::vector<double>{ 0.0, 33.0 / 1000, 67.0 / 1000, 1001.0 / 1000 }));
  // Written back with the values read (1001, though 1.001 * 1000 is 1000.9999999999999).
  const std::string text = jitter::FormatJointTable(table, '\t');
  EXPECT_EQ(text, MillisecondTable);
}

TEST(TimeUnits, ChoicesOverrideAndFormatsThatStateTheirUnitStayInSeconds)
{
  jitter::JointTable seconds = jitter::ParseJointTable(MillisecondTable, "take.tsv");
  jitter::ConvertTimes(seconds, "s", "take.tsv");
  EXPECT_EQ(seconds.TimeUnit, "s");
  EXPECT_EQ(seconds.Times[1], 33.0);
  jitter::JointTable ticks = jitter::ParseJointTable(MillisecondTable, "take.tsv");
  jitter::ConvertTimes(ticks, "100ns", "take.tsv");
  EXPECT_EQ(ticks.Times[3], 1001.0 / 1e7);
  // A TRC file states seconds: auto keeps them, whatever the step.
  jitter::JointTable trc = jitter::ParseJointTable(
    "PathFileType\t4\t(X/Y/Z)\ttake.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\t"
    "OrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n1\t1\t2\t1\tm\t1\t1\t2\n"
    "Frame#\tTime\tHead\t\t\n\t\tX1\tY1\tZ1\n\n1\t0\t1\t2\t3\n2\t5\t1\t2\t3\n",
    "take.trc");
  ASSERT_TRUE(trc.TimeUnitStated);
  jitter::ConvertTimes(trc, "auto", "take.trc");
  EXPECT_EQ(trc.TimeUnit, "s");
  EXPECT_EQ(trc.Times, (std::vector<double>{ 0.0, 5.0 }));
}

TEST(TimeUnits, BadChoicesAndCollapsingTimestampsAreErrors)
{
  jitter::JointTable table = jitter::ParseJointTable(MillisecondTable, "take.tsv");
  try
  {
    jitter::ConvertTimes(table, "h", "take.tsv");
    FAIL() << "converted";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_STREQ(error.what(), "take.tsv: unknown time unit 'h' (expected auto, s, ms, us, 100ns)");
  }
  // Two distinct timestamps that are the same number of seconds once converted.
  jitter::JointTable tiny =
    jitter::ParseJointTable("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n5e-324\t1\t2\t3\n", "tiny.tsv");
  try
  {
    jitter::ConvertTimes(tiny, "ms", "tiny.tsv");
    FAIL() << "converted";
  }
  catch (const jitter::Error& error)
  {
    EXPECT_EQ(std::string(error.what())
                .rfind("tiny.tsv: timestamps in Milliseconds must increase strictly in seconds, "
                       "but pose 1",
                  0),
      0u)
      << error.what();
  }
}

} // namespace
