// SPDX-License-Identifier: BSD-3-Clause
#include "UndoLog.h"

#include "HugePages.h"
#include "PositionLayout.h"

#include <algorithm>

namespace jitter
{

void UndoLog::Add(std::size_t sample, const double* original)
{
  if (this->Used == 0 || this->Blocks[this->Used - 1].size() == BlockEntries)
  {
    if (this->Used == this->Blocks.size())
    {
      this->Blocks.emplace_back();
      this->Blocks.back().reserve(BlockEntries);
      AdviseHugePages(this->Blocks.back().data(), BlockEntries * sizeof(UndoEntry));
    }
    ++this->Used;
  }
  this->Blocks[this->Used - 1].push_back({ sample, { original[0], original[1], original[2] } });
}

void UndoLog::Take(UndoLog& other)
{
  this->Blocks.resize(this->Used);
  for (std::size_t b = 0; b < other.Used; ++b)
  {
    this->Blocks.push_back(std::move(other.Blocks[b]));
  }
  this->Used = this->Blocks.size();
  other.Blocks.clear();
  other.Used = 0;
}

void UndoLog::Restore(double* positions)
{
  for (std::size_t b = 0; b < this->Used; ++b)
  {
    for (const UndoEntry& entry : this->Blocks[b])
    {
      std::copy_n(entry.Original, 3, positions + entry.Sample * 3);
    }
    this->Blocks[b].clear(); // capacity kept
  }
  this->Used = 0;
}

void UndoLog::Restore(double* positions, const PositionLayout& layout)
{
  if (layout.IsPoseMajor())
  {
    this->Restore(positions);
    return;
  }
  const std::size_t joints = layout.Joints();
  for (std::size_t b = 0; b < this->Used; ++b)
  {
    for (const UndoEntry& entry : this->Blocks[b])
    {
      const std::size_t pose = entry.Sample / joints;
      std::copy_n(entry.Original, 3, positions + layout.Offset(pose, entry.Sample - pose * joints));
    }
    this->Blocks[b].clear(); // capacity kept
  }
  this->Used = 0;
}

std::size_t UndoLog::Size() const
{
  std::size_t size = 0;
  for (std::size_t b = 0; b < this->Used; ++b)
  {
    size += this->Blocks[b].size();
  }
  return size;
}

std::vector<UndoEntry> UndoLog::Entries() const
{
  std::vector<UndoEntry> entries;
  entries.reserve(this->Size());
  for (std::size_t b = 0; b < this->Used; ++b)
  {
    entries.insert(entries.end(), this->Blocks[b].begin(), this->Blocks[b].end());
  }
  return entries;
}

} // namespace jitter
