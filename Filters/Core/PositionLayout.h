// SPDX-License-Identifier: BSD-3-Clause
#ifndef JitterPositionLayout_h
#define JitterPositionLayout_h

#include <cstddef>
#include <vector>

namespace jitter
{

// Where the rows of a range of joints are in an array of positions: sample (p, j) is at
// At(p, j), j being the recording's own joint number. For a pose-major array, Data is the
// array and Stride the recording's joints; for a block of joints kept together (below),
// Data is placed so that the block's first joint lands at the block's start. It never
// points before the array: the blocks before a block's first joint take a whole row of
// 3 doubles a joint for every pose, at least as much as the offset taken off.
struct PositionRows
{
  double* Data = nullptr;
  std::size_t Stride = 0; // joints a row

  double* At(std::size_t p, std::size_t j) const { return this->Data + (p * this->Stride + j) * 3; }
};

// How a recording's positions (3 doubles a sample) are laid out: pose-major (every joint of
// a pose together, the file's and the pipeline's order), or by blocks of joints, each block
// pose-major over its own joints and the blocks one after the other. Threads that correct
// different blocks then never read or write the same rows: on two cores, a thread reading
// half of every row of a pose-major array was the slower one by a fifth to a half (see
// Documentation/Performance.md).
class PositionLayout
{
public:
  // Pose-major: one block of every joint.
  PositionLayout(std::size_t poses = 0, std::size_t joints = 0);
  // Blocks [bounds[b], bounds[b + 1]): bounds start at 0, rise, and end at the joints.
  PositionLayout(std::size_t poses, std::vector<std::size_t> bounds);
  // `blocks` blocks of nearly equal widths (pose-major for one block or fewer than two joints).
  static PositionLayout InBlocks(std::size_t poses, std::size_t joints, std::size_t blocks);

  std::size_t Poses() const { return this->PoseCount; }
  std::size_t Joints() const { return this->Bounds.back(); }
  std::size_t Blocks() const { return this->Bounds.size() - 1; }
  bool IsPoseMajor() const { return this->Blocks() <= 1; }
  const std::vector<std::size_t>& BlockBounds() const { return this->Bounds; }
  std::size_t BlockBegin(std::size_t b) const { return this->Bounds[b]; }
  std::size_t BlockEnd(std::size_t b) const { return this->Bounds[b + 1]; }
  // The block that holds joint j.
  std::size_t BlockOf(std::size_t j) const;

  // The rows of block b in `array` (PositionRows: indexed by the recording's joints).
  PositionRows Rows(double* array, std::size_t b) const;
  // The rows of every block, in block order.
  std::vector<PositionRows> EveryBlockRows(double* array) const;
  // The offset in doubles of sample (p, j).
  std::size_t Offset(std::size_t p, std::size_t j) const
  {
    const std::size_t b = this->BlockOfJoint[j];
    return this->Starts[b] +
           (p * (this->Bounds[b + 1] - this->Bounds[b]) + j - this->Bounds[b]) * 3;
  }

  // Pose p, every joint in order (3 doubles each), out of `array`; or into it.
  void CopyPose(const double* array, std::size_t p, double* pose) const;
  void SetPose(double* array, std::size_t p, const double* pose) const;
  // Poses [first, last) of `from` in layout `fromLayout` into `to` in this layout (the
  // same poses and joints): the array rearranged, a range of poses at a time.
  void CopyPoses(const PositionLayout& fromLayout, const double* from, double* to,
    std::size_t first, std::size_t last) const;

  bool operator==(const PositionLayout& other) const
  {
    return this->PoseCount == other.PoseCount && this->Bounds == other.Bounds;
  }
  bool operator!=(const PositionLayout& other) const { return !(*this == other); }

private:
  void Index();

  std::size_t PoseCount = 0;
  std::vector<std::size_t> Bounds;       // blocks + 1 entries
  std::vector<std::size_t> Starts;       // where each block begins, in doubles
  std::vector<std::size_t> BlockOfJoint; // per joint
};

} // namespace jitter

#endif
