// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkJointRecordingKeys
 * @brief   The whole recording beside one time step, between the module's classes.
 *
 * A temporal source of joints (vtkJointSequenceReader) that holds every time step anyway
 * puts them in the information of each output data object it makes, so that a consumer
 * that needs every step (vtkJitterCorrectionFilter, vtkJointSequenceWriter) takes them in
 * one execution instead of one execution per step. The producer promises that, apart from
 * the point coordinates, its output is the same at every time step.
 *
 * - POSITIONS(): a vtkDoubleArray of 3 components, T x J tuples, pose-major: tuple
 *   p * J + j is joint j at time step p (the T steps announced as TIME_STEPS); or the
 *   module's own record of a recording kept by blocks of joints, which Find() turns into
 *   that array.
 * - JOINTS(): three integers: the first joint of the output and the one after its last
 *   (the output's points are those joints, in order), and J.
 *
 * The array is the producer's: read it during the request, do not keep or change it,
 * unless the producer gave it up:
 *
 * - GIVEN(), beside them: the producer keeps nothing of the array (asked to:
 *   vtkJointSequenceReader's HandOverRecording), so the consumer that finds it on its own
 *   input (not through filters in between) may take it, Claim() it so that no other
 *   consumer finds it, and change it in place instead of copying it. The producer reads
 *   its file again if asked for a time step again.
 *
 * A filter in between that hands on the very same points object at the same time step
 * (ParaView puts a pass-through filter after every source; any shallow copy does the
 * same) leaves the recording valid: Find() looks through such filters to the producer.
 *
 * - JOINT_NAMES(), in the producer's output pipeline information (set in
 *   RequestInformation): the name of every joint of the recording, so that a consumer can
 *   list them before any data flows (the filter's joint selection in ParaView's panel).
 *
 * - REFUSED(), in the producer's output pipeline information: the producer refused its file
 *   or its input and said why (or was stopped on request), and its output is empty. A
 *   consumer then gives an empty output too, without a second message about it.
 */
#ifndef vtkJointRecordingKeys_h
#define vtkJointRecordingKeys_h

#include "JitterCorrectionFiltersModule.h"

class vtkDataObject;
class vtkDataArray;
class vtkDoubleArray;
class vtkInformation;
class vtkInformationIntegerKey;
class vtkInformationIntegerVectorKey;
class vtkInformationObjectBaseKey;
class vtkInformationStringVectorKey;
class vtkJointRecordingInBlocks;

class JITTERCORRECTIONFILTERS_EXPORT vtkJointRecordingKeys
{
public:
  static vtkInformationObjectBaseKey* POSITIONS();
  static vtkInformationIntegerVectorKey* JOINTS();
  static vtkInformationStringVectorKey* JOINT_NAMES();
  static vtkInformationIntegerKey* REFUSED();
  static vtkInformationIntegerKey* GIVEN();

  // Marks (or clears) the output of pipeline information `output` as refused.
  static void SetRefused(vtkInformation* output, bool refused);
  // Whether the data of `input` (the pipeline information of an input connection) is the
  // empty output of a producer that refused, directly or through filters in between that
  // gave an empty output of their empty input.
  static bool RefusedUpstream(vtkInformation* input);

  // Attaches the whole recording to `data`: joints [first, end) of `total`; `given` when the
  // producer gives the array up (GIVEN()).
  static void Attach(vtkDataObject* data, vtkDoubleArray* positions, int first, int end, int total,
    bool given = false);
  // The same for a recording kept by blocks of joints, which Find() hands on pose-major
  // (made when first asked for).
  static void Attach(
    vtkDataObject* data, vtkJointRecordingInBlocks* recording, int first, int end, int total);

  // The whole recording behind the data of `input` (the pipeline information of an input
  // connection), if it holds `steps` time steps of the data's `points` points; null
  // otherwise. `first` and `total` say which joints the points are; `given`, when not null,
  // whether the consumer of `input` may keep the array and change it (GIVEN()).
  static vtkDoubleArray* Find(vtkInformation* input, long long steps, long long points, int& first,
    int& total, bool* given = nullptr);
  // As Find(), when the recording is kept by blocks of joints (never given): the record of
  // it, which gives its poses a range at a time (vtkJointRecordingInBlocks::CopyPoses), so
  // that a consumer reading it in order needs no pose-major copy of the whole. Null
  // otherwise.
  static vtkJointRecordingInBlocks* FindInBlocks(
    vtkInformation* input, long long steps, long long points, int& first, int& total);
  // Takes a given recording (GIVEN()) away from the data of `input`: consumers after this
  // one find none, and take the time steps one by one.
  static void Claim(vtkInformation* input);
};

#endif
