// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointRecordingKeys.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationExecutivePortKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationIntegerVectorKey.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkInformationStringVectorKey.h"
#include "vtkJointRecordingInBlocks.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

vtkInformationKeyMacro(vtkJointRecordingKeys, POSITIONS, ObjectBase);

namespace
{
// Copied downstream with the rest of the pipeline information, through every filter in
// between (ParaView puts one of its own after each source): as VTK's meta-data keys are.
class JointNamesKey : public vtkInformationStringVectorKey
{
public:
  JointNamesKey()
    : vtkInformationStringVectorKey("JOINT_NAMES", "vtkJointRecordingKeys")
  {
  }
  void CopyDefaultInformation(
    vtkInformation* request, vtkInformation* fromInfo, vtkInformation* toInfo) override
  {
    if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
    {
      this->ShallowCopy(fromInfo, toInfo);
    }
  }
};
} // namespace

vtkInformationStringVectorKey* vtkJointRecordingKeys::JOINT_NAMES()
{
  // Never deleted: VTK's key manager deletes its keys after a plugin holding this class
  // may have been unloaded.
  static JointNamesKey* const key = new JointNamesKey;
  return key;
}
vtkInformationKeyRestrictedMacro(vtkJointRecordingKeys, JOINTS, IntegerVector, 3);
vtkInformationKeyMacro(vtkJointRecordingKeys, REFUSED, Integer);
vtkInformationKeyMacro(vtkJointRecordingKeys, GIVEN, Integer);

void vtkJointRecordingKeys::SetRefused(vtkInformation* output, bool refused)
{
  if (!output)
  {
    return;
  }
  if (refused)
  {
    output->Set(REFUSED(), 1);
  }
  else
  {
    output->Remove(REFUSED());
  }
}

bool vtkJointRecordingKeys::RefusedUpstream(vtkInformation* input)
{
  constexpr int MostFiltersLookedThrough = 8;
  for (int depth = 0; input && depth <= MostFiltersLookedThrough; ++depth)
  {
    if (input->Has(REFUSED()))
    {
      return true;
    }
    // An empty output of a filter with one input, given an empty input: what it was given.
    auto* data = vtkDataSet::SafeDownCast(input->Get(vtkDataObject::DATA_OBJECT()));
    vtkExecutive* executive = nullptr;
    int port = 0;
    vtkExecutive::PRODUCER()->Get(input, executive, port);
    vtkAlgorithm* algorithm = executive ? executive->GetAlgorithm() : nullptr;
    if (!data || data->GetNumberOfPoints() > 0 || !algorithm ||
        algorithm->GetNumberOfInputPorts() != 1 || algorithm->GetNumberOfInputConnections(0) != 1)
    {
      return false;
    }
    input = executive->GetInputInformation(0, 0);
  }
  return false;
}

void vtkJointRecordingKeys::Attach(
  vtkDataObject* data, vtkDoubleArray* positions, int first, int end, int total, bool given)
{
  vtkInformation* info = data->GetInformation();
  info->Set(POSITIONS(), positions);
  info->Set(JOINTS(), first, end, total);
  if (given)
  {
    info->Set(GIVEN(), 1);
  }
  else
  {
    info->Remove(GIVEN());
  }
}

//------------------------------------------------------------------------------
void vtkJointRecordingKeys::Attach(
  vtkDataObject* data, vtkJointRecordingInBlocks* recording, int first, int end, int total)
{
  vtkInformation* info = data->GetInformation();
  info->Set(POSITIONS(), recording);
  info->Set(JOINTS(), first, end, total);
  info->Remove(GIVEN());
}

namespace
{
// The recording attached to `data`, if it is one of `steps` poses of `points` joints: a
// vtkDoubleArray, or a vtkJointRecordingInBlocks.
vtkObjectBase* AttachedTo(
  vtkDataObject* data, long long steps, long long points, int& first, int& total)
{
  vtkInformation* info = data ? data->GetInformation() : nullptr;
  if (!info || !info->Has(vtkJointRecordingKeys::POSITIONS()) ||
      !info->Has(vtkJointRecordingKeys::JOINTS()))
  {
    return nullptr;
  }
  vtkObjectBase* attached = info->Get(vtkJointRecordingKeys::POSITIONS());
  auto* positions = vtkDoubleArray::SafeDownCast(attached);
  auto* inBlocks = vtkJointRecordingInBlocks::SafeDownCast(attached);
  const int* joints = info->Get(vtkJointRecordingKeys::JOINTS());
  const vtkIdType tuples = positions  ? positions->GetNumberOfTuples()
                           : inBlocks ? inBlocks->GetNumberOfTuples()
                                      : -1;
  if ((positions && positions->GetNumberOfComponents() != 3) || joints[0] < 0 ||
      joints[1] < joints[0] || joints[2] < joints[1] || joints[1] - joints[0] != points ||
      tuples != steps * joints[2])
  {
    return nullptr;
  }
  if (!positions && !inBlocks)
  {
    return nullptr;
  }
  first = joints[0];
  total = joints[2];
  return attached;
}

// The same time steps announced, and the same one requested: a filter in between that
// shifts, scales or forces time does not hand the recording on.
bool SameTimes(vtkInformation* a, vtkInformation* b)
{
  vtkInformationDoubleKey* requested = vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP();
  vtkInformationDoubleVectorKey* steps = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (a->Has(requested) != b->Has(requested) || a->Has(steps) != b->Has(steps) ||
      a->Length(steps) != b->Length(steps))
  {
    return false;
  }
  if (a->Has(requested) && a->Get(requested) != b->Get(requested))
  {
    return false;
  }
  return !a->Has(steps) ||
         std::equal(a->Get(steps), a->Get(steps) + a->Length(steps), b->Get(steps));
}

// The information of the input of the filter that made the data of `info`, if that filter
// has one input and handed its points object on unchanged, at the same time.
vtkInformation* PassedThrough(vtkInformation* info)
{
  vtkExecutive* executive = nullptr;
  int port = 0;
  vtkExecutive::PRODUCER()->Get(info, executive, port);
  vtkAlgorithm* algorithm = executive ? executive->GetAlgorithm() : nullptr;
  if (!algorithm || algorithm->GetNumberOfInputPorts() != 1 ||
      algorithm->GetNumberOfInputConnections(0) != 1)
  {
    return nullptr;
  }
  vtkInformation* upstream = executive->GetInputInformation(0, 0);
  auto* here = vtkPointSet::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT()));
  auto* there =
    upstream ? vtkPointSet::SafeDownCast(upstream->Get(vtkDataObject::DATA_OBJECT())) : nullptr;
  if (!here || !there || !here->GetPoints() || here->GetPoints() != there->GetPoints() ||
      !SameTimes(info, upstream))
  {
    return nullptr;
  }
  return upstream;
}
} // namespace

namespace
{
// The recording behind the data of `input`, looking through filters in between.
vtkObjectBase* FindAttached(
  vtkInformation* input, long long steps, long long points, int& first, int& total, bool* given)
{
  if (given)
  {
    *given = false;
  }
  // A few filters in between at most: a pipeline made of nothing else is not expected.
  constexpr int MostFiltersLookedThrough = 8;
  for (int depth = 0; input && depth <= MostFiltersLookedThrough; ++depth)
  {
    vtkDataObject* data = input->Get(vtkDataObject::DATA_OBJECT());
    if (vtkObjectBase* attached = AttachedTo(data, steps, points, first, total))
    {
      if (given)
      {
        *given = depth == 0 && data->GetInformation()->Get(vtkJointRecordingKeys::GIVEN()) != 0;
      }
      return attached;
    }
    input = PassedThrough(input);
  }
  return nullptr;
}
} // namespace

vtkDoubleArray* vtkJointRecordingKeys::Find(
  vtkInformation* input, long long steps, long long points, int& first, int& total, bool* given)
{
  vtkObjectBase* attached = FindAttached(input, steps, points, first, total, given);
  if (auto* inBlocks = vtkJointRecordingInBlocks::SafeDownCast(attached))
  {
    return inBlocks->GetPoseMajor(); // made now, the first time
  }
  return vtkDoubleArray::SafeDownCast(attached);
}

vtkJointRecordingInBlocks* vtkJointRecordingKeys::FindInBlocks(
  vtkInformation* input, long long steps, long long points, int& first, int& total)
{
  return vtkJointRecordingInBlocks::SafeDownCast(
    FindAttached(input, steps, points, first, total, nullptr));
}

void vtkJointRecordingKeys::Claim(vtkInformation* input)
{
  vtkDataObject* data = input ? input->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
  if (data)
  {
    vtkInformation* info = data->GetInformation();
    info->Remove(POSITIONS());
    info->Remove(JOINTS());
    info->Remove(GIVEN());
  }
}
