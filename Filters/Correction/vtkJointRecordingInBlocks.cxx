// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointRecordingInBlocks.h"

#include "PositionLayout.h"

#include "vtkDoubleArray.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

vtkStandardNewMacro(vtkJointRecordingInBlocks);

//------------------------------------------------------------------------------
vtkJointRecordingInBlocks::vtkJointRecordingInBlocks() = default;
vtkJointRecordingInBlocks::~vtkJointRecordingInBlocks() = default;

//------------------------------------------------------------------------------
void vtkJointRecordingInBlocks::SetRecording(
  vtkDoubleArray* positions, std::size_t poses, std::vector<std::size_t> bounds)
{
  this->Blocks = positions;
  this->Poses = poses;
  this->Bounds = std::move(bounds);
  this->PoseMajor = nullptr;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkIdType vtkJointRecordingInBlocks::GetNumberOfTuples() const
{
  return this->Blocks ? this->Blocks->GetNumberOfTuples() : 0;
}

//------------------------------------------------------------------------------
vtkDoubleArray* vtkJointRecordingInBlocks::GetPoseMajor()
{
  if (this->PoseMajor || !this->Blocks || this->Bounds.size() < 2)
  {
    return this->PoseMajor;
  }
  const vtkIdType tuples = this->Blocks->GetNumberOfTuples();
  auto poseMajor = vtkSmartPointer<vtkDoubleArray>::New();
  poseMajor->SetNumberOfComponents(3);
  poseMajor->SetNumberOfTuples(tuples);
  if (poseMajor->GetNumberOfTuples() != tuples)
  {
    return nullptr;
  }
  this->CopyPoses(0, this->Poses, poseMajor->GetPointer(0));
  this->PoseMajor = poseMajor;
  return this->PoseMajor;
}

//------------------------------------------------------------------------------
void vtkJointRecordingInBlocks::CopyPoses(std::size_t first, std::size_t last, double* rows) const
{
  if (!this->Blocks || this->Bounds.size() < 2 || first >= last)
  {
    return;
  }
  const jitter::PositionLayout from(this->Poses, this->Bounds);
  const std::size_t width = this->Bounds.back() * 3;
  vtkSMPTools::For(static_cast<vtkIdType>(first), static_cast<vtkIdType>(last), 1 << 10,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (auto p = static_cast<std::size_t>(begin); p < static_cast<std::size_t>(end); ++p)
      {
        from.CopyPose(this->Blocks->GetPointer(0), p, rows + (p - first) * width);
      }
    });
}

//------------------------------------------------------------------------------
void vtkJointRecordingInBlocks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Poses: " << this->Poses << "\n";
  os << indent << "Blocks: " << (this->Bounds.empty() ? 0 : this->Bounds.size() - 1) << "\n";
  os << indent << "PoseMajor: " << (this->PoseMajor ? "made" : "not made") << "\n";
}
