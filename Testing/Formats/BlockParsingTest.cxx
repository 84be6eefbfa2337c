// SPDX-License-Identifier: BSD-3-Clause
// Long tables are parsed in blocks of lines, perhaps at once (Blocks.h): the table and
// every message must be what reading the rows one by one gives, wherever a block starts,
// whichever order the blocks run in, from memory or from a file.
#include "AtomicFile.h"
#include "Blocks.h"
#include "FormatRegistry.h"
#include "JitterError.h"
#include "TableText.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace
{

// Three threads taking the blocks from the last: another order than one after the other.
void BackwardsOnThreads(std::size_t blocks, const std::function<void(std::size_t)>& work)
{
  std::atomic<std::size_t> left{ blocks };
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t)
  {
    threads.emplace_back(
      [&]
      {
        for (std::size_t n = left.fetch_sub(1); n > 0 && n <= blocks; n = left.fetch_sub(1))
        {
          work(n - 1);
        }
      });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
}

// Restores one block after the other however a test ends.
struct RunnerForTest
{
  explicit RunnerForTest(jitter::BlockRunner runner) { jitter::SetBlockRunner(runner); }
  ~RunnerForTest() { jitter::SetBlockRunner(nullptr); }
};

// Halves and whole numbers only, so that the expected doubles are exact by construction.
double Coordinate(std::size_t row, std::size_t value)
{
  return static_cast<double>((row * 7 + value * 3) % 2001) * 0.5 - 500.0;
}
double Time(std::size_t row)
{
  return static_cast<double>(row) * 0.25;
}

struct TableSource
{
  std::string Content;
  std::size_t HeaderLine = 0;
  std::size_t Joints = 0;
};

// A header, then `rows` rows; a few rows in other shapes (blank lines between rows,
// padded and quoted cells, Windows line ends) that take the slow path.
TableSource MakeTable(std::size_t rows, std::size_t joints)
{
  TableSource text;
  text.Joints = joints;
  text.Content = "Subject\tsynthetic\nTimestamp";
  for (std::size_t j = 0; j < joints; ++j)
  {
    for (const char* axis : { "_X", "_Y", "_Z" })
    {
      text.Content += "\tJ" + std::to_string(j) + axis;
    }
  }
  text.Content += '\n';
  text.HeaderLine = 2;
  char number[32];
  for (std::size_t r = 0; r < rows; ++r)
  {
    std::snprintf(number, sizeof(number), "%.2f", Time(r));
    text.Content += r % 997 == 5 ? std::string(" ") + number + " " : std::string(number);
    for (std::size_t v = 0; v < 3 * joints; ++v)
    {
      std::snprintf(number, sizeof(number), "%.1f", Coordinate(r, v));
      text.Content += '\t';
      text.Content += r % 1009 == 7 && v == 1 ? std::string("\"") + number + "\"" : number;
    }
    text.Content += r % 1013 == 11 ? "\r\n" : "\n";
    if (r % 1019 == 13)
    {
      text.Content += "\n \t\n";
    }
  }
  return text;
}

void ExpectTable(const jitter::JointTable& table, std::size_t rows, std::size_t joints)
{
  ASSERT_EQ(table.Times.size(), rows);
  ASSERT_EQ(table.Positions.size(), rows * joints * 3);
  for (std::size_t r = 0; r < rows; ++r)
  {
    ASSERT_EQ(table.Times[r], Time(r)) << "row " << r;
    for (std::size_t v = 0; v < 3 * joints; ++v)
    {
      ASSERT_EQ(table.Positions[r * joints * 3 + v], Coordinate(r, v))
        << "row " << r << " value " << v;
    }
  }
}

// The error message of parsing `text`, empty if it parses.
std::string ParseError(const std::string& text)
{
  try
  {
    jitter::ParseJointTable(text, "long.tsv");
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  return {};
}

// The file line of row r: the metadata line, the header, the rows before and the blank
// lines between them.
std::size_t LineOfRow(std::size_t r)
{
  std::size_t blanks = 0;
  for (std::size_t before = 0; before < r; ++before)
  {
    blanks += before % 1019 == 13 ? 2 : 0;
  }
  return 3 + r + blanks;
}

// Replaces the text of row r's cell `cell` (0 the timestamp) with `replacement`.
std::string WithCell(
  const TableSource& text, std::size_t r, std::size_t cell, const std::string& replacement)
{
  std::size_t at = 0;
  for (std::size_t line = 1; line < LineOfRow(r); ++line)
  {
    at = text.Content.find('\n', at) + 1;
  }
  for (std::size_t c = 0; c < cell; ++c)
  {
    at = text.Content.find('\t', at) + 1;
  }
  const std::size_t end = text.Content.find_first_of("\t\r\n", at);
  std::string changed = text.Content;
  changed.replace(at, end - at, replacement);
  return changed;
}

} // namespace

TEST(BlockParsing, ALongTableReadsTheSameHoweverItsBlocksRun)
{
  // About 18 MB: three chunks of the file, seventy blocks.
  const std::size_t rows = 40000;
  const std::size_t joints = 24;
  const TableSource text = MakeTable(rows, joints);
  ASSERT_GT(text.Content.size(), std::size_t(16) << 20);
  jitter_testing::TemporaryFolder folder;
  const std::string path = folder.File("long.tsv");
  jitter::WriteFileAtomically(path, text.Content);

  for (jitter::BlockRunner runner : { jitter::BlockRunner(nullptr), &BackwardsOnThreads })
  {
    RunnerForTest use(runner);
    SCOPED_TRACE(runner ? "blocks backwards on three threads" : "blocks one after the other");
    const jitter::JointTable fromMemory = jitter::ParseJointTable(text.Content, "long.tsv");
    ExpectTable(fromMemory, rows, joints);
    ASSERT_EQ(fromMemory.Metadata.size(), 1u);
    EXPECT_EQ(fromMemory.Metadata[0].second, "synthetic");
    const jitter::JointTable fromFile = jitter::ReadJointTableFile(path);
    ExpectTable(fromFile, rows, joints);
  }
}

TEST(BlockParsing, AnErrorAnywhereNamesItsLineAndColumn)
{
  // Every row of a table of a few blocks in turn: whichever block holds it, and whether
  // it opens a block, the message is the one of a row read on its own.
  const std::size_t rows = 1000;
  const TableSource text = MakeTable(rows, 20);
  ASSERT_GT(text.Content.size(), std::size_t(1) << 18); // more than one block
  RunnerForTest use(&BackwardsOnThreads);
  for (std::size_t r = 1; r < rows; ++r)
  {
    const std::string line = "long.tsv: line " + std::to_string(LineOfRow(r)) + ": ";
    ASSERT_EQ(
      ParseError(WithCell(text, r, 5, "oops")), line + "column 6 (J1_Y): 'oops' is not a number")
      << "row " << r;
    char previous[32];
    std::snprintf(previous, sizeof(previous), "%.2f", Time(r - 1));
    ASSERT_EQ(ParseError(WithCell(text, r, 0, previous)),
      line + "timestamps must increase strictly, but " + jitter::detail::Text(Time(r - 1)) +
        " follows " + jitter::detail::Text(Time(r - 1)))
      << "row " << r;
  }
}

TEST(BlockParsing, TheFirstOfTwoErrorsIsTheOneReported)
{
  // A bad cell in a late row and a timestamp out of order in an early one: the early one,
  // as reading row by row meets it, though its block may be parsed last.
  const TableSource text = MakeTable(3000, 30);
  RunnerForTest use(&BackwardsOnThreads);
  TableSource late = text;
  late.Content = WithCell(text, 2900, 7, "late");
  const std::string both = WithCell(late, 40, 0, "0");
  EXPECT_EQ(ParseError(both), "long.tsv: line " + std::to_string(LineOfRow(40)) +
                                ": timestamps must increase strictly, but 0 follows " +
                                jitter::detail::Text(Time(39)));
}
