// SPDX-License-Identifier: BSD-3-Clause
// The registry: which format claims which content, which one writes which name, and the
// properties every registered format must have.
#include "FormatRegistry.h"
#include "AtomicFile.h"
#include "JitterError.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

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
  EXPECT_EQ(names, (std::set<std::string>{ "table", "qtm", "trc" }));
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
