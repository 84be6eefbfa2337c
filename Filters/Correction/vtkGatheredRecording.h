// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGatheredRecording
 * @brief   The whole input of vtkJitterCorrectionFilter, gathered from its time steps.
 *
 * The filter corrects a whole recording, but the pipeline hands it one time step per
 * execution. This class takes those steps in, one after the other (or all at once when
 * upstream attaches the whole recording, vtkJointRecordingKeys), keeps what every output
 * step needs (positions, structure, point arrays that change with time, the unit), and
 * gives the input back after a correction changed it in place: from the upstream array the
 * recording was taken from when it came whole, or else from an undo log. No second copy of
 * the recording is kept.
 *
 * Not a VTK object: a part of the filter, private to the module.
 */
#ifndef vtkGatheredRecording_h
#define vtkGatheredRecording_h

#include "PositionLayout.h"
#include "UndoLog.h"
#include "vtkSmartPointer.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

class vtkAbstractArray;
class vtkDoubleArray;
class vtkInformation;
class vtkPointData;
class vtkPolyData;

class vtkGatheredRecording
{
public:
  /// Forgets the input: the next time step taken is the first again.
  void Forget();

  ///@{
  /// Gathering. TimeToRequest() is the time step to ask upstream for: the next one while
  /// gathering, the last one taken once done (upstream then need not execute again).
  /// Take() copies that step of the input (`input`, the information of the input
  /// connection) in, and tells whether another step is needed.
  /// A piece of a distributed recording may hold no joints at all (`emptyAllowed`).
  bool IsGathering() const { return this->Gathering; }
  bool IsComplete() const { return this->Complete; }
  std::size_t StepsTaken() const { return this->NextStep; }
  double TimeToRequest(const std::vector<double>& times);
  bool Take(vtkInformation* input, const std::vector<double>& times, bool emptyAllowed);
  ///@}

  /// Why the input was refused (empty when it was not): what and at which step.
  const std::string& Error() const { return this->Problem; }

  ///@{
  /// The gathered recording: positions, 3 per joint (corrected in place by the filter),
  /// laid out as GetLayout() says. A recording handed over is the producer's array, pose-major;
  /// a copy is laid out in as many blocks of joints as the SMP backend has threads when it
  /// is made, so that the threads correcting the blocks never share a row.
  vtkIdType GetNumberOfJoints() const { return this->Joints; }
  vtkDoubleArray* GetPositionArray() const { return this->Positions; }
  double* GetPositions() const;
  const jitter::PositionLayout& GetLayout() const { return this->Layout; }
  ///@}

  /// The names of the JointName point array, empty where it has none.
  const std::vector<std::string>& GetJointNames() const { return this->Names; }
  /// The input's LengthUnit field array, empty if it has none.
  const std::string& GetLengthUnit() const { return this->Unit; }
  /// The first step: cells, cell data, field data.
  vtkPolyData* GetStructure() const { return this->Structure; }
  /// Adds the input's point arrays at time step `step` to `pd`.
  void AddPointArrays(std::size_t step, vtkPointData* pd) const;

  ///@{
  /// Undoing a correction. The undo log to fill while correcting is null when the
  /// originals are in the array the recording was taken from. Restore() puts the input
  /// back into the positions, given the labels of the last correction (IsChanged()): it
  /// may run twice, copying an original over an original.
  jitter::UndoLog* UndoLogToFill();
  /// Whether the positions are the producer's own array, given up to this consumer
  /// (vtkJointRecordingKeys GIVEN()): without an undo log, nothing else holds the originals.
  bool IsHandedOver() const { return this->HandedOver; }
  void KeepUndo(jitter::UndoLog& entries);
  void Restore(const std::vector<std::uint8_t>& labels);
  /// Whether Restore() can be done a range of poses at a time (RestorePoses), on any
  /// thread: when the originals are in the upstream array and `labels` are this
  /// recording's.
  bool RestoresByPoses(const std::vector<std::uint8_t>& labels) const;
  /// Restore() for poses [first, last) only.
  void RestorePoses(const std::vector<std::uint8_t>& labels, std::size_t first, std::size_t last);
  /// The input's positions at `step`, 3 per joint, as they were before the correction
  /// that gave `labels`: the corrected samples' originals, from where Restore() takes them.
  void CopyInputStep(
    std::size_t step, const std::vector<std::uint8_t>& labels, double* positions) const;
  ///@}

private:
  bool Gather(
    vtkInformation* info, const std::vector<double>& times, std::size_t step, bool emptyAllowed);
  bool Start(vtkPolyData* input, const std::vector<double>& times, bool emptyAllowed);
  bool TakeWhole(vtkInformation* input);
  // The array the positions are copied into, sized for the whole recording; false (and the
  // recording refused) when memory is short.
  bool AllocatePositions();
  bool TakeArrays(vtkPolyData* input, const std::vector<double>& times, std::size_t step);
  bool Fail(const std::string& why);

  // Gathering.
  bool Whole = false;      // the recording came whole with the first step
  bool HandedOver = false; // ... and is the producer's array, given up
  bool Gathering = false;
  bool Complete = false;
  std::size_t NextStep = 0;
  double LastRequested = 0.0;
  std::string Problem;

  std::size_t Poses = 0;
  vtkIdType Joints = 0;
  vtkSmartPointer<vtkDoubleArray> Positions;
  jitter::PositionLayout Layout;
  // A pose whose points are not doubles, as doubles: kept from step to step.
  std::vector<double> PoseAsDoubles;
  vtkSmartPointer<vtkPolyData> Structure;
  std::string Unit;
  std::vector<std::string> Names;
  struct PointArray
  {
    vtkSmartPointer<vtkAbstractArray> FirstStep;
    vtkSmartPointer<vtkAbstractArray> Stacked; // every step's tuples, once they differ
  };
  std::vector<PointArray> PointArrays;

  // Where the originals are: the upstream array (this process's joints from SourceFirst
  // of SourceTotal per pose), or the undo log.
  vtkSmartPointer<vtkDoubleArray> Source;
  std::size_t SourceFirst = 0;
  std::size_t SourceTotal = 0;
  jitter::UndoLog Undo;
  // The undo log by sample, for CopyInputStep(): made when first needed after a correction.
  mutable std::vector<jitter::UndoEntry> UndoBySample;
  mutable bool UndoSorted = false;
};

#endif
