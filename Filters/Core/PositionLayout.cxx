// SPDX-License-Identifier: BSD-3-Clause
#include "PositionLayout.h"

#include "JitterError.h"

#include <algorithm>
#include <string>

namespace jitter
{

PositionLayout::PositionLayout(std::size_t poses, std::size_t joints)
  : PoseCount(poses)
  , Bounds{ 0, joints }
{
  this->Index();
}

PositionLayout::PositionLayout(std::size_t poses, std::vector<std::size_t> bounds)
  : PoseCount(poses)
  , Bounds(std::move(bounds))
{
  if (this->Bounds.size() < 2 || this->Bounds.front() != 0 ||
      !std::is_sorted(this->Bounds.begin(), this->Bounds.end()))
  {
    throw Error("blocks of joints must start at joint 0 and follow one another");
  }
  this->Index();
}

PositionLayout PositionLayout::InBlocks(std::size_t poses, std::size_t joints, std::size_t blocks)
{
  blocks = std::max<std::size_t>(1, std::min(blocks, joints));
  std::vector<std::size_t> bounds(blocks + 1);
  for (std::size_t b = 0; b <= blocks; ++b)
  {
    bounds[b] = joints * b / blocks;
  }
  return PositionLayout(poses, std::move(bounds));
}

void PositionLayout::Index()
{
  const std::size_t blocks = this->Bounds.size() - 1;
  this->Starts.assign(blocks, 0);
  this->BlockOfJoint.assign(this->Bounds.back(), 0);
  std::size_t start = 0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    this->Starts[b] = start;
    start += this->PoseCount * (this->Bounds[b + 1] - this->Bounds[b]) * 3;
    std::fill(this->BlockOfJoint.begin() + static_cast<std::ptrdiff_t>(this->Bounds[b]),
      this->BlockOfJoint.begin() + static_cast<std::ptrdiff_t>(this->Bounds[b + 1]), b);
  }
}

std::size_t PositionLayout::BlockOf(std::size_t j) const
{
  return this->BlockOfJoint[j];
}

PositionRows PositionLayout::Rows(double* array, std::size_t b) const
{
  const std::size_t width = this->Bounds[b + 1] - this->Bounds[b];
  if (this->PoseCount == 0)
  {
    return { array, width };
  }
  return { array + this->Starts[b] - this->Bounds[b] * 3, width };
}

std::vector<PositionRows> PositionLayout::EveryBlockRows(double* array) const
{
  std::vector<PositionRows> rows;
  rows.reserve(this->Blocks());
  for (std::size_t b = 0; b < this->Blocks(); ++b)
  {
    rows.push_back(this->Rows(array, b));
  }
  return rows;
}

void PositionLayout::CopyPose(const double* array, std::size_t p, double* pose) const
{
  for (std::size_t b = 0; b + 1 < this->Bounds.size(); ++b)
  {
    const std::size_t width = this->Bounds[b + 1] - this->Bounds[b];
    std::copy_n(array + this->Starts[b] + p * width * 3, width * 3, pose + this->Bounds[b] * 3);
  }
}

void PositionLayout::SetPose(double* array, std::size_t p, const double* pose) const
{
  for (std::size_t b = 0; b + 1 < this->Bounds.size(); ++b)
  {
    const std::size_t width = this->Bounds[b + 1] - this->Bounds[b];
    std::copy_n(pose + this->Bounds[b] * 3, width * 3, array + this->Starts[b] + p * width * 3);
  }
}

void PositionLayout::CopyPoses(const PositionLayout& fromLayout, const double* from, double* to,
  std::size_t first, std::size_t last) const
{
  if (fromLayout.Joints() != this->Joints() || fromLayout.Poses() != this->Poses())
  {
    throw Error("positions of " + std::to_string(fromLayout.Poses()) + " poses x " +
                std::to_string(fromLayout.Joints()) + " joints copied into " +
                std::to_string(this->Poses()) + " x " + std::to_string(this->Joints()));
  }
  // Block by block of either layout, each piece a run of joints contiguous in both.
  for (std::size_t p = first; p < last; ++p)
  {
    for (std::size_t j = 0; j < this->Joints();)
    {
      const std::size_t a = fromLayout.BlockOf(j);
      const std::size_t b = this->BlockOf(j);
      const std::size_t end = std::min(fromLayout.BlockEnd(a), this->BlockEnd(b));
      std::copy_n(from + fromLayout.Offset(p, j), (end - j) * 3, to + this->Offset(p, j));
      j = end;
    }
  }
}

} // namespace jitter
