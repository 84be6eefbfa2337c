// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkJitterCorrectionFilter
 * @brief   Removes twitches and jumps from temporal joint positions.
 *
 * The input is a temporal vtkPolyData: one time step per pose (TIME_STEPS holds the
 * timestamps, in seconds) and the same points at every step, point j being joint j.
 * On its first request the filter pulls every time step from upstream once (in a single
 * execution when upstream hands the whole recording over with the first step, as
 * vtkJointSequenceReader does), corrects the whole recording, and keeps the result; any
 * later time request is answered from that result without executing upstream again. Its
 * outputs carry the corrected recording the same way, for vtkJointSequenceWriter. A property change
 * recomputes from the kept input; a change upstream pulls the input again.
 *
 * Each output step is the input step's structure (cells, point, cell and field arrays)
 * with corrected point coordinates, plus the point arrays `ArtifactType` (unsigned char:
 * 0 none, 1 twitch, 2 jump, 3 held, 4 detected but left), `Speed` (m/s along the
 * corrected trajectory, 0 at the first pose) and `Missing` (unsigned char, 1 where the
 * input sample is missing), and the field arrays `NumberOfTwitches`,
 * `NumberOfJumps` and `NumberOfCorrectedPoints` (totals over the whole recording). The
 * correction is recorded in the recording's metadata as the reference toolbox records it:
 * the string field array `processing_steps` (a Python literal list of dicts) gets the
 * entry `{'processing_type': 'correct_jitter', 'velocity_threshold': ..., ...}` appended,
 * and is added, with its key in `RecordingMetadataKeys`, when the input has none.
 *
 * Cells and cell data come from the first time step; point arrays that differ between
 * steps are kept per step. With KeepInputPositions, every step also has the point array
 * `InputPosition` (the input coordinates), to compare a joint's trajectory before and
 * after (ParaView's Plot Selection Over Time draws both).
 *
 * Progress is reported while the recording is taken in (step by step when upstream does
 * not hand it over whole; progress text "Taking the recording in") and while it is
 * corrected ("Correcting jitter", by poses, from the blocks of joints the calling thread
 * runs: all of them with the sequential SMP backend). An observer of the progress events
 * may stop the filter (SetAbortExecute(1)): its outputs are then empty, without an error,
 * nothing kept is left half corrected, and the filter is out of date, so that the next
 * request for output port 0 runs it again (the tables asked for in the same update, as
 * ParaView asks for every port in turn, stay empty).
 *
 * Output port 1 is a vtkTable of the detected events, one row each, in pose order:
 * `Joint` (index), `JointName`, `Type` (twitch, jump, held, detected), `FirstPose`,
 * `LastPose`, `StartTime`, `EndTime` (s) and `PeakSpeed` (m/s, the fastest step of the
 * input across the event), `VelocityThreshold` and `Window` (what the row's joint was
 * corrected with). It is the same at every time.
 *
 * Output port 2 is a vtkTable of how fast each joint moves in the input, to help choosing
 * thresholds: one row per joint, `Joint`, `JointName`, `Corrected` (1 unless switched
 * off), `MeasuredSteps` (steps between consecutive poses with neither sample missing), the
 * speeds `Percentile50`, `Percentile90`, `Percentile99`, `Percentile99_9` and `Maximum`
 * (m/s, percentiles as NumPy's default computes them), `VelocityThreshold` (the joint's)
 * and `StepsAboveThreshold` (measured steps faster than it).
 *
 * Distributed (piece r of N on process r of the Controller's N, as ParaView's pvbatch and
 * pvserver ask): each process corrects the joints of its piece, a contiguous block of the
 * recording's joints in rank order (what vtkJointSequenceReader delivers). The totals and
 * the artifact table are then shared, so that every process holds the whole recording's
 * figures, with joint indices of the whole recording. The correction is the same, bit for
 * bit, whatever the number of processes.
 */
#ifndef vtkJitterCorrectionFilter_h
#define vtkJitterCorrectionFilter_h

#include "JitterCorrectionFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for the controller

class vtkMultiProcessController;
class vtkTable;

#include <cstddef>
#include <memory>

class JITTERCORRECTIONFILTERS_EXPORT vtkJitterCorrectionFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkJitterCorrectionFilter* New();
  vtkTypeMacro(vtkJitterCorrectionFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum WindowUnits
  {
    POSES = 0,
    SECONDS = 1,
    MILLISECONDS = 2
  };

  enum InterpolationMethods
  {
    DEFAULT = 0,
    LINEAR = 1,
    CUBIC = 2,
    PCHIP = 3,
    AKIMA = 4,
    NEAREST = 5,
    NEAREST_UP = 6,
    PREVIOUS = 7,
    NEXT = 8,
    ZERO = 9,
    SLINEAR = 10,
    QUADRATIC = 11
  };

  enum LengthUnits
  {
    AUTO = 0,
    METERS = 1,
    CENTIMETERS = 2,
    MILLIMETERS = 3
  };

  ///@{
  /**
   * Speed above which a movement between two poses is an artifact, in m/s (> 0).
   * Default 1.0.
   */
  vtkSetMacro(VelocityThreshold, double);
  vtkGetMacro(VelocityThreshold, double);
  ///@}

  ///@{
  /**
   * How far after a fast movement the filter looks for the joint to come back, in
   * WindowUnit (a whole number of poses, or a duration). Default 5.
   */
  vtkSetMacro(Window, double);
  vtkGetMacro(Window, double);
  ///@}

  ///@{
  /**
   * Unit of Window: POSES (default), SECONDS or MILLISECONDS.
   */
  vtkSetMacro(WindowUnit, int);
  vtkGetMacro(WindowUnit, int);
  void SetWindowUnitToPoses() { this->SetWindowUnit(POSES); }
  void SetWindowUnitToSeconds() { this->SetWindowUnit(SECONDS); }
  void SetWindowUnitToMilliseconds() { this->SetWindowUnit(MILLISECONDS); }
  ///@}

  ///@{
  /**
   * How corrected samples are estimated. DEFAULT: the straight line between the two poses
   * that bound the artifact. The others re-estimate every corrected sample from all the
   * joint's remaining samples: LINEAR, CUBIC (not-a-knot spline), PCHIP (monotone cubic),
   * AKIMA, and SciPy's interp1d kinds as the reference toolbox offers them: NEAREST (a
   * sample on the midpoint takes the earlier one), NEAREST_UP (the later one), PREVIOUS,
   * NEXT, ZERO (the previous sample), SLINEAR (degree-1 B-spline), QUADRATIC (the
   * interpolating degree-2 B-spline). See Documentation/Algorithm.md.
   */
  vtkSetMacro(InterpolationMethod, int);
  vtkGetMacro(InterpolationMethod, int);
  ///@}

  ///@{
  /**
   * Whether twitches (short false detections that come back) and jumps (a joint that
   * moves to a new place too fast) are corrected. When off, the event is left as it is
   * and labelled "detected". Both on by default.
   */
  vtkSetMacro(CorrectTwitches, vtkTypeBool);
  vtkGetMacro(CorrectTwitches, vtkTypeBool);
  vtkBooleanMacro(CorrectTwitches, vtkTypeBool);
  vtkSetMacro(CorrectJumps, vtkTypeBool);
  vtkGetMacro(CorrectJumps, vtkTypeBool);
  vtkBooleanMacro(CorrectJumps, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether a joint at exactly (0, 0, 0) is a missing sample, as some systems write an
   * untracked marker. A joint with a NaN coordinate is always missing. Missing samples
   * pass through unchanged and are never used as a reference or interpolation knot.
   * Off by default.
   */
  vtkSetMacro(TreatZerosAsMissing, vtkTypeBool);
  vtkGetMacro(TreatZerosAsMissing, vtkTypeBool);
  vtkBooleanMacro(TreatZerosAsMissing, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether every output step also has the point array `InputPosition`: the coordinates
   * of the input at that step (3 components, in the input's unit). Off by default.
   */
  vtkSetMacro(KeepInputPositions, vtkTypeBool);
  vtkGetMacro(KeepInputPositions, vtkTypeBool);
  vtkBooleanMacro(KeepInputPositions, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether output port 1 lists the artifacts, a row each (on by default). Off, the table
   * has its columns and no rows, and the events are neither kept nor merged: for a program
   * that never looks at the list, which on a very dirty hour has millions of rows (VTK
   * makes every output port at once, so the list cannot wait until it is asked for).
   */
  vtkSetMacro(ListArtifacts, vtkTypeBool);
  vtkGetMacro(ListArtifacts, vtkTypeBool);
  vtkBooleanMacro(ListArtifacts, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether output port 2 sums up each joint's input speeds (percentiles, steps above the
   * threshold; on by default). Off, the table has its columns and no rows, and no speed is
   * measured or sorted.
   */
  vtkSetMacro(SummarizeSpeeds, vtkTypeBool);
  vtkGetMacro(SummarizeSpeeds, vtkTypeBool);
  vtkBooleanMacro(SummarizeSpeeds, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Unit of the input coordinates. AUTO (default) takes the string field-data array
   * `LengthUnit` of the input ("m", "cm" or "mm") when there is one, else metres.
   */
  vtkSetMacro(LengthUnit, int);
  vtkGetMacro(LengthUnit, int);
  ///@}

  ///@{
  /**
   * Which joints are corrected, by name: every joint unless switched off. A joint switched
   * off passes through unchanged, with label 0 and no events, and is left out of the
   * totals. GetNumberOfJoints() and GetJointName() give the input's joints once the filter
   * has seen it (ParaView's selection list). A name that is none of the input's joints
   * (matched exactly, else in any letter case) is an error naming it.
   */
  void SetJointStatus(const char* name, int status);
  int GetJointStatus(const char* name);
  void EnableAllJoints();
  int GetNumberOfJoints();
  const char* GetJointName(int index);
  ///@}

  ///@{
  /**
   * A joint's own velocity threshold (m/s) and window (in WindowUnit), as text: an empty
   * one is the filter's own. Add one joint at a time; a joint added again takes its later
   * values. A value that is not a number, or that the filter's own property would refuse,
   * is an error naming the joint; nothing is then corrected.
   */
  void AddJointParameters(const char* name, const char* threshold, const char* window);
  void ClearJointParameters();
  ///@}

  ///@{
  /**
   * The joint selection as ParaView's array-selection widgets call it (the joints listed as
   * a reader lists its arrays): the same as GetNumberOfJoints(), GetJointName(),
   * GetJointStatus() and SetJointStatus().
   */
  int GetNumberOfJointArrays() { return this->GetNumberOfJoints(); }
  const char* GetJointArrayName(int index) { return this->GetJointName(index); }
  int GetJointArrayStatus(const char* name) { return this->GetJointStatus(name); }
  void SetJointArrayStatus(const char* name, int status) { this->SetJointStatus(name, status); }
  ///@}

  /**
   * How many times the whole recording has been corrected since this filter was made.
   * Lets callers and tests see that a time request was served from the kept result.
   */
  vtkGetMacro(NumberOfCorrections, int);

  ///@{
  /**
   * The processes that share totals and events when the input is distributed, one piece
   * per process. The global controller by default; none (or a single process) means the
   * input is the whole recording.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  /// Newer than anything while an execution stopped on request is not done again.
  vtkMTimeType GetMTime() override;

protected:
  vtkJitterCorrectionFilter();
  ~vtkJitterCorrectionFilter() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double VelocityThreshold = 1.0;
  double Window = 5.0;
  int WindowUnit = POSES;
  int InterpolationMethod = DEFAULT;
  vtkTypeBool CorrectTwitches = 1;
  vtkTypeBool CorrectJumps = 1;
  int LengthUnit = AUTO;
  vtkTypeBool TreatZerosAsMissing = 0;
  vtkTypeBool KeepInputPositions = 0;
  vtkTypeBool ListArtifacts = 1;
  vtkTypeBool SummarizeSpeeds = 1;
  int NumberOfCorrections = 0;
  vtkSmartPointer<vtkMultiProcessController> Controller;

private:
  // False when stopped on request, the input put back as it came.
  bool Correct();
  // `stopped`: this process was stopped, and shares nothing but that.
  void Share(vtkMultiProcessController* group, bool stopped);
  // Every joint named in the selection or the parameters is one of the input's, once the
  // names of the whole recording are known; else the result is an error naming them.
  void CheckJointNames();
  void FillOutput(std::size_t step, vtkPolyData* output);
  // The artifact table, in the columns of `last` (the table it replaces) or of `spare` (the
  // one before) where nothing else holds them.
  void FillEvents(vtkTable* table, vtkTable* last = nullptr, vtkTable* spare = nullptr);
  void FillSpeeds(vtkTable* table);

  vtkJitterCorrectionFilter(const vtkJitterCorrectionFilter&) = delete;
  void operator=(const vtkJitterCorrectionFilter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
