// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkJointRecordingInBlocks
 * @brief   A whole recording kept by blocks of joints, handed on pose-major when asked.
 *
 * vtkJitterCorrectionFilter keeps its own copy of a recording by blocks of joints (each
 * block's joints together across the poses), so that the threads correcting the blocks
 * never share a row. A consumer of the whole recording (vtkJointRecordingKeys) reads it
 * pose-major: this object, attached in its place, makes that array the first time it is
 * asked for, and only then. Most updates (a view showing one time step) never ask.
 *
 * Not part of the module's interface: made by the filter, read through
 * vtkJointRecordingKeys::Find().
 */
#ifndef vtkJointRecordingInBlocks_h
#define vtkJointRecordingInBlocks_h

#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <cstddef>
#include <vector>

class vtkDoubleArray;

class vtkJointRecordingInBlocks : public vtkObject
{
public:
  static vtkJointRecordingInBlocks* New();
  vtkTypeMacro(vtkJointRecordingInBlocks, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The recording: `poses` poses of the joints in blocks [bounds[b], bounds[b + 1]), each
  /// block pose-major over its joints, the blocks one after the other in `positions`.
  /// Kept by reference: it must not change while this object is attached.
  void SetRecording(vtkDoubleArray* positions, std::size_t poses, std::vector<std::size_t> bounds);

  /// Poses times joints: the tuples of the pose-major array.
  vtkIdType GetNumberOfTuples() const;
  /// The joints of a pose.
  std::size_t GetNumberOfJoints() const { return this->Bounds.empty() ? 0 : this->Bounds.back(); }
  /// Poses [first, last), pose-major, into `rows` (3 doubles a joint): what GetPoseMajor()
  /// holds there, without making it.
  void CopyPoses(std::size_t first, std::size_t last, double* rows) const;
  /// The recording pose-major (tuple p * J + j is joint j at pose p), made on the SMP
  /// threads the first time; null when memory is short.
  vtkDoubleArray* GetPoseMajor();
  /// Whether GetPoseMajor() has made its array.
  bool IsPoseMajorMade() const { return this->PoseMajor != nullptr; }

protected:
  vtkJointRecordingInBlocks();
  ~vtkJointRecordingInBlocks() override;

private:
  vtkJointRecordingInBlocks(const vtkJointRecordingInBlocks&) = delete;
  void operator=(const vtkJointRecordingInBlocks&) = delete;

  vtkSmartPointer<vtkDoubleArray> Blocks;
  std::size_t Poses = 0;
  std::vector<std::size_t> Bounds;
  vtkSmartPointer<vtkDoubleArray> PoseMajor;
};

#endif
