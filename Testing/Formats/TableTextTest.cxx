// SPDX-License-Identifier: BSD-3-Clause
// The text of a file as the parsers see it: whole lines in the order of the file, however
// they are asked for, with the file read ahead while they are worked on.
#include "TableText.h"
#include "AtomicFile.h"
#include "HugePages.h"
#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace
{

// Lines of every length from empty to well over the room kept before text read ahead
// (256 KB), each starting with its own number, so that a line out of place is seen.
std::vector<std::string> MakeLines()
{
  std::vector<std::string> lines;
  std::uint32_t state = 12345;
  for (std::size_t n = 1; n <= 400; ++n)
  {
    state = state * 1664525u + 1013904223u;
    std::size_t length = state % 5000;
    if (n % 17 == 0)
    {
      length = (std::size_t(300) << 10) + state % (std::size_t(900) << 10); // 0.3-1.2 MB
    }
    std::string line = std::to_string(n) + ":";
    line.resize(line.size() + length, static_cast<char>('a' + n % 26));
    lines.push_back(line);
  }
  return lines;
}

struct OpenFile
{
  explicit OpenFile(const std::string& path)
    : File(std::fopen(path.c_str(), "rb"))
  {
  }
  ~OpenFile()
  {
    if (this->File)
    {
      std::fclose(this->File);
    }
  }
  std::FILE* File;
};

} // namespace

TEST(TableText, AFileReadsAsItsLinesHoweverTheyAreAskedFor)
{
  const std::vector<std::string> lines = MakeLines();
  std::string content;
  for (const std::string& line : lines)
  {
    content += line + "\n";
  }
  ASSERT_GT(content.size(), std::size_t(12) << 20); // several chunks read ahead
  jitter_testing::TemporaryFolder folder;
  const std::string path = folder.File("lines.txt");
  jitter::WriteFileAtomically(path, content);

  // Chunks of several sizes (from less than a line to several megabytes), with single
  // lines and looks at the next line in between.
  for (std::size_t atLeast : { std::size_t(1), std::size_t(100) << 10, std::size_t(3) << 20 })
  {
    SCOPED_TRACE("chunks of at least " + std::to_string(atLeast) + " bytes");
    OpenFile file(path);
    ASSERT_TRUE(file.File);
    jitter::detail::TableText text(file.File, content.size(), "lines.txt");
    std::string read;
    std::size_t line = 0;
    for (std::size_t turn = 0;; ++turn)
    {
      std::string_view got;
      if (turn % 3 == 2)
      {
        const std::string_view next = text.PeekContentLine();
        if (line < lines.size())
        {
          ASSERT_EQ(next, lines[line]) << "line " << line + 1;
        }
        if (!text.NextLine(got))
        {
          break;
        }
        ASSERT_EQ(text.LineNumber(), line + 1);
        read += std::string(got) + "\n";
        ++line;
        continue;
      }
      if (!text.NextLines(got, atLeast))
      {
        break;
      }
      ASSERT_EQ(got.back(), '\n');
      const std::size_t count = static_cast<std::size_t>(std::count(got.begin(), got.end(), '\n'));
      text.SkipLineNumbers(count);
      line += count;
      read += got;
    }
    EXPECT_EQ(line, lines.size());
    EXPECT_TRUE(read == content) << "the lines read differ from the file's";
    EXPECT_TRUE(text.Empty());
  }
}

TEST(TableText, AFileLeftBeforeItsEndIsLeftCleanly)
{
  // A parser that fails on its first chunk drops the text while the next is being read.
  std::string content;
  for (std::size_t n = 0; n < 200000; ++n)
  {
    content += std::to_string(n) + "\t1.5\t2.5\t3.5\n";
  }
  jitter_testing::TemporaryFolder folder;
  const std::string path = folder.File("left.txt");
  jitter::WriteFileAtomically(path, content);
  for (int attempt = 0; attempt < 20; ++attempt)
  {
    OpenFile file(path);
    std::string_view got;
    {
      jitter::detail::TableText text(file.File, content.size(), "left.txt");
      ASSERT_TRUE(text.NextLines(got, std::size_t(1) << 20));
      ASSERT_EQ(got.substr(0, 10), "0\t1.5\t2.5\t");
    }
    // The file was read no further than what was asked for and what was read ahead.
    const long at = std::ftell(file.File);
    EXPECT_GT(at, 0);
    EXPECT_LE(static_cast<std::size_t>(at), content.size());
  }
}

TEST(PageBuffer, LargeBuffersStartOnAHugePage)
{
  const jitter::PageBuffer small(1000);
  EXPECT_EQ(small.size(), 1000u);
  ASSERT_NE(small.data(), nullptr);
  for (std::size_t bytes : { std::size_t(1) << 20, (std::size_t(5) << 20) + 17 })
  {
    jitter::PageBuffer buffer(bytes);
    ASSERT_EQ(buffer.size(), bytes);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(buffer.data()) % jitter::HugePageBytes, 0u);
    buffer.data()[0] = 'a';
    buffer.data()[bytes - 1] = 'z';
    jitter::PageBuffer moved(std::move(buffer));
    EXPECT_EQ(buffer.data(), nullptr);
    EXPECT_EQ(buffer.size(), 0u);
    ASSERT_EQ(moved.size(), bytes);
    EXPECT_EQ(moved.data()[0], 'a');
    EXPECT_EQ(moved.data()[bytes - 1], 'z');
    jitter::PageBuffer assigned;
    assigned = std::move(moved);
    EXPECT_EQ(assigned.data()[bytes - 1], 'z');
  }
  EXPECT_EQ(jitter::PageBuffer().data(), nullptr);
}

TEST(PageBuffer, ReleasedBuffersServeLaterOnes)
{
  constexpr std::size_t MB = std::size_t(1) << 20;
  jitter::ReleaseKeptPageBuffers();
  EXPECT_EQ(jitter::KeptPageBufferBytes(), 0u);
  char* first = nullptr;
  {
    jitter::PageBuffer buffer(5 * MB);
    first = buffer.data();
    std::memcpy(first + 3 * MB, "kept", 4);
  }
  EXPECT_EQ(jitter::KeptPageBufferBytes(), 6 * MB); // whole huge pages
  {
    // Less than half of the kept mapping: a new one, the kept one left for a larger buffer.
    jitter::PageBuffer small(2 * MB);
    EXPECT_NE(small.data(), first);
    EXPECT_EQ(jitter::KeptPageBufferBytes(), 6 * MB);
    // At least half: the kept mapping, with its pages and what they held.
    jitter::PageBuffer again(4 * MB);
    ASSERT_EQ(again.data(), first);
    EXPECT_EQ(again.size(), 4 * MB);
    EXPECT_EQ(std::memcmp(again.data() + 3 * MB, "kept", 4), 0);
    EXPECT_EQ(jitter::KeptPageBufferBytes(), 0u);
  }
  EXPECT_EQ(jitter::KeptPageBufferBytes(), 8 * MB); // both kept: 2 MB and 6 MB
  jitter::ReleaseKeptPageBuffers();
  // Four kept at most: of six released, the first four.
  {
    std::vector<jitter::PageBuffer> buffers;
    for (int b = 0; b < 6; ++b)
    {
      buffers.emplace_back(10 * MB);
    }
  }
  EXPECT_EQ(jitter::KeptPageBufferBytes(), 40 * MB);
  // And 64 MB at most: of two 40 MB buffers, one is kept.
  jitter::ReleaseKeptPageBuffers();
  {
    jitter::PageBuffer one(40 * MB);
    jitter::PageBuffer two(40 * MB);
  }
  EXPECT_EQ(jitter::KeptPageBufferBytes(), 40 * MB);
  // Taken again, none is left.
  std::vector<jitter::PageBuffer> taken;
  taken.emplace_back(30 * MB);
  EXPECT_EQ(jitter::KeptPageBufferBytes(), 0u);
  jitter::ReleaseKeptPageBuffers();
}

TEST(PageBuffer, AForkedChildNeitherTakesNorKeepsTheParentsBuffers)
{
  // A fork may copy the mutex of the kept buffers held by a thread the child does not
  // have: the child leaves them alone, and its own buffers are given back, not kept.
  constexpr std::size_t MB = std::size_t(1) << 20;
  jitter::ReleaseKeptPageBuffers();
  char* kept = nullptr;
  {
    jitter::PageBuffer buffer(4 * MB);
    kept = buffer.data();
  }
  ASSERT_EQ(jitter::KeptPageBufferBytes(), 4 * MB);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    int failures = jitter::KeptPageBufferBytes() == 0 ? 0 : 1;
    {
      jitter::PageBuffer own(4 * MB);
      failures += own.data() != kept && own.data() != nullptr ? 0 : 2;
      own.data()[4 * MB - 1] = 'x';
    }
    failures += jitter::KeptPageBufferBytes() == 0 ? 0 : 4;
    ::_exit(failures);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  // The parent's are as they were.
  EXPECT_EQ(jitter::KeptPageBufferBytes(), 4 * MB);
  jitter::PageBuffer again(4 * MB);
  EXPECT_EQ(again.data(), kept);
  jitter::ReleaseKeptPageBuffers();
}
