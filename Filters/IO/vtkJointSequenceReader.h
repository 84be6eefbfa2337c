// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkJointSequenceReader
 * @brief   Reads a motion-capture recording (one pose per time step) as a temporal vtkPolyData.
 *
 * Four formats, told apart by their content: wide tables (a header row
 * `Timestamp <Joint>_X <Joint>_Y <Joint>_Z ...`, tab or comma separated, optionally after
 * `key<TAB>value` metadata lines; `<Joint> X` and `<Joint>.X` also accepted), Qualisys
 * Track Manager TSV exports (millimetres), TRC files (OpenSim; empty cells are missing
 * samples, NaN) and C3D files (any processor type and storage; an invalid sample is
 * missing; the string field array `SourceFile` names the file). The output holds one point (double
 * precision) and one vertex per joint, the string point array `JointName`, the string field array
 * `LengthUnit` ("m" unless the file says otherwise), the file's metadata (every key, in
 * the file's order, in the string field array `RecordingMetadataKeys`, and the value of each in a
 * string field array named by the key: see vtkJointArrays::MetadataArrayName), and
 * announces the timestamps as TIME_STEPS. It honours piece requests: piece r of N holds the r-th of
 * N contiguous blocks of joints (bones whose ends fall in different pieces are left out), so that
 * MPI processes each read and correct a share of the joints. Every output also carries the whole
 * recording, by reference, for consumers that need every time step at once
 * (vtkJitterCorrectionFilter, vtkJointSequenceWriter). A malformed file is an error naming the
 * file and the line; the output is then empty and GetErrorCode() is not vtkErrorCode::NoError.
 */
#ifndef vtkJointSequenceReader_h
#define vtkJointSequenceReader_h

#include "JitterCorrectionIOModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

namespace jitter
{
struct JointTable;
}

class JITTERCORRECTIONIO_EXPORT vtkJointSequenceReader : public vtkPolyDataAlgorithm
{
public:
  static vtkJointSequenceReader* New();
  vtkTypeMacro(vtkJointSequenceReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read, or a folder of Kinect frames (or a pattern such as `take/frame_*`).
   * Setting it forgets any file added with AddFileName().
   */
  void SetFileName(const char* name);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Several files read as the frames of one recording, one pose each, in the order of the
   * index in their names (`frame_<index>.json`): what ParaView passes when a numbered series
   * is opened as one. The first file added is FileName.
   */
  void AddFileName(const char* name);
  void RemoveAllFileNames();
  int GetNumberOfFileNames() const;
  ///@}

  ///@{
  /**
   * When the joint names are those of a known skeleton (Kinect v2, or a subset of it),
   * add a line cell per bone so that the recording draws as a stick figure. Vertices only
   * otherwise. On by default.
   */
  vtkSetMacro(ConnectSkeleton, vtkTypeBool);
  vtkGetMacro(ConnectSkeleton, vtkTypeBool);
  vtkBooleanMacro(ConnectSkeleton, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Kinect frames say how sure the sensor was of each joint (the point array
   * TrackingState: 2 Tracked, 1 Inferred, 0 NotTracked). When on, a NotTracked sample is a
   * missing one (NaN) and gets corrected across; off by default, as the reference toolbox
   * keeps such samples. No effect on recordings without tracking states.
   */
  vtkSetMacro(TreatNotTrackedAsMissing, vtkTypeBool);
  vtkGetMacro(TreatNotTrackedAsMissing, vtkTypeBool);
  vtkBooleanMacro(TreatNotTrackedAsMissing, vtkTypeBool);
  ///@}

  enum TimeUnits
  {
    AUTO = 0,
    SECONDS = 1,
    MILLISECONDS = 2,
    MICROSECONDS = 3,
    HUNDRED_NANOSECONDS = 4
  };

  ///@{
  /**
   * Unit of the file's timestamps. AUTO (default): seconds where the format states them
   * (Qualisys, TRC); otherwise the reference toolbox's rule, from the step between the
   * first two poses: 1000 or more is 100 ns ticks, 1 or more milliseconds, less seconds.
   * TIME_STEPS are seconds whatever the unit; the string field array `TimeUnit` names the
   * file's unit (s, ms, us, 100ns), in which vtkJointSequenceWriter writes them back.
   */
  vtkSetClampMacro(TimeUnit, int, AUTO, HUNDRED_NANOSECONDS);
  vtkGetMacro(TimeUnit, int);
  ///@}

  ///@{
  /**
   * For a pipeline whose reader feeds one consumer once (jitter-correct): the whole
   * recording the output carries (vtkJointRecordingKeys) is handed over, and the first
   * consumer that needs it whole (the filter, the writer) takes it and works on it in
   * place, instead of copying it beside the reader's own: one full-size buffer fewer.
   * Asked for a time step again, the reader reads its file again. Off by default: in an
   * interactive pipeline the reader keeps the recording for any number of consumers.
   */
  vtkSetMacro(HandOverRecording, vtkTypeBool);
  vtkGetMacro(HandOverRecording, vtkTypeBool);
  vtkBooleanMacro(HandOverRecording, vtkTypeBool);
  ///@}

  /**
   * Whether the file looks like a joint table (used by ParaView to pick the reader).
   */
  int CanReadFile(const char* fileName);

  ///@{
  /**
   * Figures of the last file read (0 before a successful read).
   */
  vtkIdType GetNumberOfPoses() const;
  vtkIdType GetNumberOfJoints() const;
  /// The name of joint `index` (0 to GetNumberOfJoints() - 1), or null.
  const char* GetJointName(vtkIdType index) const;
  ///@}

  /**
   * The file is parsed when its information is requested, reporting progress by bytes
   * read (progress text "Reading <file name>"). An observer of the progress events may
   * stop the reading (SetAbortExecute(1)): the output is then empty, without an error,
   * and the reader is out of date, so that the next update reads the file again.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkJointSequenceReader();
  ~vtkJointSequenceReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  vtkTypeBool ConnectSkeleton = 1;
  vtkTypeBool TreatNotTrackedAsMissing = 0;
  int TimeUnit = AUTO;
  vtkTypeBool HandOverRecording = 0;

private:
  vtkJointSequenceReader(const vtkJointSequenceReader&) = delete;
  void operator=(const vtkJointSequenceReader&) = delete;

  // The positions once more, after they were given up to a consumer (vtkJointRecordingKeys
  // GIVEN()); false, having said why, when the file cannot be read or has changed.
  bool ReadPositionsAgain();
  // The file read into `table`; false, having said why (or marked the stop), when it cannot
  // be read.
  bool ReadTable(jitter::JointTable& table);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
