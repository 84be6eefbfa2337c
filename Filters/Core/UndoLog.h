// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterUndoLog_h
#define JitterUndoLog_h

#include <cstddef>
#include <vector>

namespace jitter
{

class PositionLayout;

// The original value of a sample the correction changed, so that the input can be had
// back without keeping a second copy of the recording.
struct UndoEntry
{
  std::size_t Sample; // pose * joints + joint
  double Original[3];
};

// The originals of every changed sample, in fixed-size blocks: it grows without ever
// moving what it holds (a long dirty recording changes millions of samples).
class UndoLog
{
public:
  void Add(std::size_t sample, const double* original);
  // Moves the other log's blocks into this one. Its own empty blocks are let go: the
  // entries come from logs filled apart (one per thread), which have blocks of their own,
  // so a recording corrected again and again holds the originals of its last correction
  // only.
  void Take(UndoLog& other);
  // Puts the originals back: the positions become the input again. Then empties the log,
  // keeping its memory for the next correction (a property change corrects again).
  void Restore(double* positions);
  // The same into positions laid out as `layout` says (Sample is a pose-major number).
  void Restore(double* positions, const PositionLayout& layout);
  std::size_t Size() const;
  // How many entries the blocks held could take, in use or not.
  std::size_t Room() const { return this->Blocks.size() * BlockEntries; }
  // Every entry, in the order they were added.
  std::vector<UndoEntry> Entries() const;

private:
  // 8 MiB blocks: of a very dirty recording's log, most pages are huge ones (HugePages.h).
  static constexpr std::size_t BlockEntries = 1 << 18;
  std::vector<std::vector<UndoEntry>> Blocks;
  std::size_t Used = 0; // blocks in use; the others are empty and kept for reuse
};

} // namespace jitter

#endif
