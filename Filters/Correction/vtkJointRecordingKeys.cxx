// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJointRecordingKeys.h"

#include "vtkDataObject.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerVectorKey.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkInformationStringVectorKey.h"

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

void vtkJointRecordingKeys::Attach(
  vtkDataObject* data, vtkDoubleArray* positions, int first, int end, int total)
{
  vtkInformation* info = data->GetInformation();
  info->Set(POSITIONS(), positions);
  info->Set(JOINTS(), first, end, total);
}

vtkDoubleArray* vtkJointRecordingKeys::Find(
  vtkDataObject* data, long long steps, long long points, int& first, int& total)
{
  vtkInformation* info = data ? data->GetInformation() : nullptr;
  if (!info || !info->Has(POSITIONS()) || !info->Has(JOINTS()))
  {
    return nullptr;
  }
  auto* positions = vtkDoubleArray::SafeDownCast(info->Get(POSITIONS()));
  const int* joints = info->Get(JOINTS());
  if (!positions || positions->GetNumberOfComponents() != 3 || joints[0] < 0 ||
      joints[1] < joints[0] || joints[2] < joints[1] || joints[1] - joints[0] != points ||
      positions->GetNumberOfTuples() != steps * joints[2])
  {
    return nullptr;
  }
  first = joints[0];
  total = joints[2];
  return positions;
}
