// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkJointArrays
 * @brief   Names of the arrays a joint recording carries, and how they are read.
 *
 * The contract between the module's classes and their users: the reader writes these
 * arrays, the filter reads some and adds others, the writer reads them back. One place
 * for the names, and for the look-ups the classes share.
 */
#ifndef vtkJointArrays_h
#define vtkJointArrays_h

#include "JitterCorrectionFiltersModule.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkDataSet;
class vtkInformation;

class JITTERCORRECTIONFILTERS_EXPORT vtkJointArrays
{
public:
  ///@{
  /// Point arrays: the joint names (strings), and what the filter adds.
  static constexpr const char* JointName = "JointName";
  static constexpr const char* ArtifactType = "ArtifactType";
  static constexpr const char* Speed = "Speed";
  static constexpr const char* Missing = "Missing";
  ///@}

  ///@{
  /// Field arrays: the unit of the coordinates (a string: m, cm or mm), and the totals
  /// the filter adds.
  static constexpr const char* LengthUnit = "LengthUnit";
  /// The unit the file's timestamps are in (s, ms, us or 100ns), the one they are written
  /// back in; TIME_STEPS are seconds whatever it is.
  static constexpr const char* TimeUnit = "TimeUnit";
  static constexpr const char* NumberOfTwitches = "NumberOfTwitches";
  static constexpr const char* NumberOfJumps = "NumberOfJumps";
  static constexpr const char* NumberOfCorrectedPoints = "NumberOfCorrectedPoints";
  ///@}

  /// The TIME_STEPS of a pipeline information object; empty when it has none.
  static std::vector<double> TimeSteps(vtkInformation* info);

  /// The joint names of `data` (its JointName point array), one per point; an empty
  /// string for a point the array does not name, and for every point without the array.
  static std::vector<std::string> JointNames(vtkDataSet* data);

  /// Replaces the empty names by `Joint<i>`, i counted from `first`, the index of the
  /// first of them in the whole recording.
  static void NameUnnamedJoints(std::vector<std::string>& names, vtkIdType first);

  /// The LengthUnit field array's value; empty when there is none.
  static std::string LengthUnitOf(vtkDataObject* data);

  /// The value of the string field array `name`; empty when there is none.
  static std::string FieldText(vtkDataObject* data, const char* name);
};

#endif
