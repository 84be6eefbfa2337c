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
 *   p * J + j is joint j at time step p (the T steps announced as TIME_STEPS).
 * - JOINTS(): three integers: the first joint of the output and the one after its last
 *   (the output's points are those joints, in order), and J.
 *
 * The array is the producer's: read it during the request, do not keep or change it.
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

class JITTERCORRECTIONFILTERS_EXPORT vtkJointRecordingKeys
{
public:
  static vtkInformationObjectBaseKey* POSITIONS();
  static vtkInformationIntegerVectorKey* JOINTS();
  static vtkInformationStringVectorKey* JOINT_NAMES();
  static vtkInformationIntegerKey* REFUSED();

  // Marks (or clears) the output of pipeline information `output` as refused.
  static void SetRefused(vtkInformation* output, bool refused);
  // Whether the data of `input` (the pipeline information of an input connection) is the
  // empty output of a producer that refused, directly or through filters in between that
  // gave an empty output of their empty input.
  static bool RefusedUpstream(vtkInformation* input);

  // Attaches the whole recording to `data`: joints [first, end) of `total`.
  static void Attach(vtkDataObject* data, vtkDoubleArray* positions, int first, int end, int total);

  // The whole recording behind the data of `input` (the pipeline information of an input
  // connection), if it holds `steps` time steps of the data's `points` points; null
  // otherwise. `first` and `total` say which joints the points are.
  static vtkDoubleArray* Find(
    vtkInformation* input, long long steps, long long points, int& first, int& total);
};

#endif
