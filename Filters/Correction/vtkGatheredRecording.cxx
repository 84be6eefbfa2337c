// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGatheredRecording.h"

#include "HugePages.h"
#include "Labels.h"
#include "vtkJointArrays.h"
#include "vtkJointRecordingKeys.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace
{

// Arrays the filter computes; an input array of the same name (from an earlier run of the
// filter) is replaced, not passed through.
bool IsComputedArray(const char* name)
{
  return name && (std::strcmp(name, vtkJointArrays::ArtifactType) == 0 ||
                   std::strcmp(name, vtkJointArrays::Speed) == 0 ||
                   std::strcmp(name, vtkJointArrays::Missing) == 0);
}

std::string StepText(const std::vector<double>& times, std::size_t step)
{
  std::ostringstream s;
  s.precision(17);
  s << "time step " << step << " (t = " << times[step] << " s)";
  return s.str();
}

} // namespace

//------------------------------------------------------------------------------
void vtkGatheredRecording::Forget()
{
  this->Gathering = false;
  this->Complete = false;
  this->NextStep = 0;
  this->Problem.clear();
  this->Poses = 0;
  this->Joints = 0;
  this->Positions = nullptr; // a new array next time: a consumer may still hold this one
  this->Layout = jitter::PositionLayout();
  this->Structure = nullptr;
  this->Unit.clear();
  this->Names.clear();
  this->PointArrays.clear();
  this->Source = nullptr;
  this->Whole = false;
  this->HandedOver = false;
  this->Undo = jitter::UndoLog();
  this->UndoBySample.clear();
  this->UndoSorted = false;
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::Fail(const std::string& why)
{
  this->Forget();
  this->Problem = why;
  return false;
}

//------------------------------------------------------------------------------
double* vtkGatheredRecording::GetPositions() const
{
  return this->Positions ? this->Positions->GetPointer(0) : nullptr;
}

//------------------------------------------------------------------------------
double vtkGatheredRecording::TimeToRequest(const std::vector<double>& times)
{
  if (!this->Complete && this->Problem.empty())
  {
    this->Gathering = true;
    this->LastRequested = times[this->NextStep];
  }
  return this->LastRequested;
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::Take(
  vtkInformation* info, const std::vector<double>& times, bool emptyAllowed)
{
  const bool taken = this->Gather(info, times, this->NextStep, emptyAllowed);
  if (taken && !this->Whole && ++this->NextStep < times.size())
  {
    return true;
  }
  this->Gathering = false;
  this->Complete = this->Problem.empty();
  return false;
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::Gather(
  vtkInformation* info, const std::vector<double>& times, std::size_t step, bool emptyAllowed)
{
  vtkPolyData* input = vtkPolyData::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT()));
  const vtkIdType points = input ? input->GetNumberOfPoints() : 0;
  if (step == 0)
  {
    if (!this->Start(input, times, emptyAllowed))
    {
      return false;
    }
  }
  else if (points != this->Joints)
  {
    return this->Fail("the number of points changes from " + std::to_string(this->Joints) + " at " +
                      StepText(times, 0) + " to " + std::to_string(points) + " at " +
                      StepText(times, step) + "; every time step must hold the same joints");
  }
  if (points == 0)
  {
    return this->AllocatePositions();
  }
  // The whole recording may come with the first step: then it is taken at once. A producer
  // that handed its own over to a consumer before has none at the step it still holds,
  // and reads it again for the next.
  if (step <= 1 && this->TakeWhole(info))
  {
    return this->Problem.empty();
  }
  if (!this->AllocatePositions())
  {
    return false;
  }

  vtkDataArray* coordinates = input->GetPoints()->GetData();
  if (auto* doubles = vtkDoubleArray::SafeDownCast(coordinates))
  {
    this->Layout.SetPose(this->GetPositions(), step, doubles->GetPointer(0));
  }
  else
  {
    this->PoseAsDoubles.resize(static_cast<std::size_t>(points) * 3);
    double* pose = this->PoseAsDoubles.data();
    vtkJointArrays::PointsAsDoubles(input, pose);
    this->Layout.SetPose(this->GetPositions(), step, pose);
  }
  return step == 0 || this->TakeArrays(input, times, step);
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::Start(
  vtkPolyData* input, const std::vector<double>& times, bool emptyAllowed)
{
  const vtkIdType points = input ? input->GetNumberOfPoints() : 0;
  if (points == 0 && !emptyAllowed)
  {
    return this->Fail("the input has no points (joints) at " + StepText(times, 0));
  }
  this->Poses = times.size();
  this->Joints = points;
  // The positions' own array is made only when they are copied (AllocatePositions): a
  // recording handed over whole is corrected where it is.
  this->Positions = nullptr;
  this->Structure = vtkSmartPointer<vtkPolyData>::New();
  if (!input)
  {
    return true;
  }
  this->Structure->CopyStructure(input);
  this->Structure->GetCellData()->ShallowCopy(input->GetCellData());
  this->Structure->GetFieldData()->ShallowCopy(input->GetFieldData());
  this->Unit = vtkJointArrays::LengthUnitOf(input);
  this->Names = vtkJointArrays::JointNames(input);
  vtkPointData* pd = input->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(a);
    if (array && array->GetName() && !IsComputedArray(array->GetName()))
    {
      this->PointArrays.push_back({ array, nullptr });
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::AllocatePositions()
{
  const auto samples = static_cast<vtkIdType>(this->Poses) * this->Joints;
  if (this->Positions && this->Positions->GetNumberOfTuples() == samples)
  {
    return true;
  }
  this->Positions = vtkSmartPointer<vtkDoubleArray>::New();
  this->Positions->SetNumberOfComponents(3);
  this->Positions->SetNumberOfTuples(samples);
  if (this->Positions->GetNumberOfTuples() != samples)
  {
    return this->Fail("not enough memory to keep the recording");
  }
  jitter::AdviseHugePages(
    this->GetPositions(), static_cast<std::size_t>(samples) * 3 * sizeof(double));
  const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  this->Layout = jitter::PositionLayout::InBlocks(
    this->Poses, static_cast<std::size_t>(this->Joints), static_cast<std::size_t>(threads));
  return true;
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::TakeWhole(vtkInformation* input)
{
  int first = 0;
  int total = 0;
  bool given = false;
  vtkDoubleArray* all = vtkJointRecordingKeys::Find(
    input, static_cast<long long>(this->Poses), this->Joints, first, total, &given);
  if (!all)
  {
    return false;
  }
  this->Whole = true;
  if (given && first == 0 && total == this->Joints)
  {
    // Given up by the producer: corrected where it is, the originals of what a correction
    // changes kept, when they are needed, in the undo log, as for a recording taken step by
    // step (IsHandedOver()). No copy of the whole recording is made, nor its pages given.
    this->Positions = all;
    this->Layout = jitter::PositionLayout(this->Poses, static_cast<std::size_t>(this->Joints));
    this->HandedOver = true;
    vtkJointRecordingKeys::Claim(input);
    return true;
  }
  if (!this->AllocatePositions())
  {
    return true; // taken, and refused (Problem)
  }
  const double* source = all->GetPointer(0);
  double* target = this->GetPositions();
  const auto stride = static_cast<std::size_t>(total) * 3;
  const jitter::PositionLayout& layout = this->Layout;
  // On the SMP threads: the copy's pages are new, and giving them (the kernel clears each
  // one) costs more than the copy itself; each thread is given its own share.
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Poses), 1 << 12,
    [=, &layout](vtkIdType begin, vtkIdType end)
    {
      for (auto p = static_cast<std::size_t>(begin); p < static_cast<std::size_t>(end); ++p)
      {
        layout.SetPose(target, p, source + p * stride + static_cast<std::size_t>(first) * 3);
      }
    });
  this->Source = all;
  this->SourceFirst = static_cast<std::size_t>(first);
  this->SourceTotal = static_cast<std::size_t>(total);
  return true;
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::TakeArrays(
  vtkPolyData* input, const std::vector<double>& times, std::size_t step)
{
  const vtkIdType points = this->Joints;
  for (auto& entry : this->PointArrays)
  {
    vtkAbstractArray* array = input->GetPointData()->GetAbstractArray(entry.FirstStep->GetName());
    if (array == entry.FirstStep.GetPointer())
    {
      continue; // the same array object at every step: kept once
    }
    if (!array || array->GetNumberOfComponents() != entry.FirstStep->GetNumberOfComponents() ||
        array->GetDataType() != entry.FirstStep->GetDataType())
    {
      return this->Fail(std::string("the point array '") + entry.FirstStep->GetName() +
                        "' is missing or changes type at " + StepText(times, step));
    }
    if (!entry.Stacked)
    {
      entry.Stacked.TakeReference(entry.FirstStep->NewInstance());
      entry.Stacked->SetName(entry.FirstStep->GetName());
      entry.Stacked->SetNumberOfComponents(entry.FirstStep->GetNumberOfComponents());
      entry.Stacked->SetNumberOfTuples(static_cast<vtkIdType>(this->Poses) * points);
      for (std::size_t s = 0; s < step; ++s)
      {
        entry.Stacked->InsertTuples(static_cast<vtkIdType>(s) * points, points, 0, entry.FirstStep);
      }
    }
    entry.Stacked->InsertTuples(static_cast<vtkIdType>(step) * points, points, 0, array);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkGatheredRecording::AddPointArrays(std::size_t step, vtkPointData* pd) const
{
  const vtkIdType joints = this->Joints;
  const std::size_t first = step * static_cast<std::size_t>(joints);
  for (const auto& entry : this->PointArrays)
  {
    if (!entry.Stacked)
    {
      pd->AddArray(entry.FirstStep);
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> slice;
    slice.TakeReference(entry.Stacked->NewInstance());
    slice->SetName(entry.Stacked->GetName());
    slice->SetNumberOfComponents(entry.Stacked->GetNumberOfComponents());
    slice->SetNumberOfTuples(joints);
    slice->InsertTuples(0, joints, static_cast<vtkIdType>(first), entry.Stacked);
    pd->AddArray(slice);
  }
}

//------------------------------------------------------------------------------
jitter::UndoLog* vtkGatheredRecording::UndoLogToFill()
{
  return this->Source ? nullptr : &this->Undo;
}

//------------------------------------------------------------------------------
void vtkGatheredRecording::KeepUndo(jitter::UndoLog& entries)
{
  this->Undo.Take(entries);
  this->UndoSorted = false;
}

//------------------------------------------------------------------------------
void vtkGatheredRecording::Restore(const std::vector<std::uint8_t>& labels)
{
  if (!this->Positions)
  {
    return;
  }
  if (!this->Source)
  {
    this->Undo.Restore(this->GetPositions(), this->Layout);
    this->UndoBySample.clear();
    this->UndoSorted = false;
    return;
  }
  if (!this->RestoresByPoses(labels))
  {
    return; // no correction has labelled anything yet
  }
  // Every label is read: on the SMP threads, a property change being mostly this and the
  // correction.
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Poses), 1 << 12,
    [&](vtkIdType first, vtkIdType last) {
      this->RestorePoses(labels, static_cast<std::size_t>(first), static_cast<std::size_t>(last));
    });
}

//------------------------------------------------------------------------------
bool vtkGatheredRecording::RestoresByPoses(const std::vector<std::uint8_t>& labels) const
{
  return this->Positions && this->Source &&
         labels.size() == this->Poses * static_cast<std::size_t>(this->Joints);
}

//------------------------------------------------------------------------------
void vtkGatheredRecording::RestorePoses(
  const std::vector<std::uint8_t>& labels, std::size_t first, std::size_t last)
{
  // A correction changes only the samples it labels so: they are copied back.
  const auto joints = static_cast<std::size_t>(this->Joints);
  const double* source = this->Source->GetPointer(0);
  const jitter::PositionLayout& layout = this->Layout;
  const std::vector<jitter::PositionRows> blocks = layout.EveryBlockRows(this->GetPositions());
  // Pose after pose, each pose's upstream row read once, in order.
  for (std::size_t p = first; p < last; ++p)
  {
    const double* from = source + (p * this->SourceTotal + this->SourceFirst) * 3;
    const std::uint8_t* row = labels.data() + p * joints;
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      double* to = blocks[b].At(p, 0);
      for (std::size_t j = layout.BlockBegin(b); j < layout.BlockEnd(b); ++j)
      {
        if (jitter::IsChanged(row[j]))
        {
          // Three stores, not a call to memmove for 24 bytes: a dirty recording has
          // millions of them.
          to[3 * j] = from[3 * j];
          to[3 * j + 1] = from[3 * j + 1];
          to[3 * j + 2] = from[3 * j + 2];
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkGatheredRecording::CopyInputStep(
  std::size_t step, const std::vector<std::uint8_t>& labels, double* positions) const
{
  const auto joints = static_cast<std::size_t>(this->Joints);
  const std::size_t first = step * joints;
  this->Layout.CopyPose(this->GetPositions(), step, positions);
  if (labels.size() != this->Poses * joints)
  {
    return; // nothing corrected
  }
  if (this->Source)
  {
    const double* source = this->Source->GetPointer(0);
    for (std::size_t j = 0; j < joints; ++j)
    {
      if (jitter::IsChanged(labels[first + j]))
      {
        std::copy_n(
          source + (step * this->SourceTotal + this->SourceFirst + j) * 3, 3, positions + j * 3);
      }
    }
    return;
  }
  if (!this->UndoSorted)
  {
    // A sample is logged once, when first changed; stable, so that the first entry of a
    // sample is its original in any case.
    this->UndoBySample = this->Undo.Entries();
    std::stable_sort(this->UndoBySample.begin(), this->UndoBySample.end(),
      [](const jitter::UndoEntry& a, const jitter::UndoEntry& b) { return a.Sample < b.Sample; });
    this->UndoSorted = true;
  }
  auto entry = std::lower_bound(this->UndoBySample.begin(), this->UndoBySample.end(), first,
    [](const jitter::UndoEntry& e, std::size_t sample) { return e.Sample < sample; });
  for (; entry != this->UndoBySample.end() && entry->Sample < first + joints; ++entry)
  {
    if (entry == this->UndoBySample.begin() || (entry - 1)->Sample != entry->Sample)
    {
      std::copy_n(entry->Original, 3, positions + (entry->Sample - first) * 3);
    }
  }
}
