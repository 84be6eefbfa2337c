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
#include "vtkSmartPointer.h" // for the arrays made
#include "vtkStringArray.h"  // for the arrays made
#include "vtkType.h"

#include <string>
#include <utility>
#include <vector>

class vtkDataObject;
class vtkDataSet;
class vtkInformation;
class vtkPointSet;

class JITTERCORRECTIONFILTERS_EXPORT vtkJointArrays
{
public:
  ///@{
  /// Point arrays: the joint names (strings), and what the filter adds.
  static constexpr const char* JointName = "JointName";
  static constexpr const char* ArtifactType = "ArtifactType";
  static constexpr const char* Speed = "Speed";
  static constexpr const char* Missing = "Missing";
  /// Kinect's tracking state of each joint (an unsigned char point array: 2 Tracked,
  /// 1 Inferred, 0 NotTracked), for recordings read from Kinect frames.
  static constexpr const char* TrackingState = "TrackingState";
  /// The input's coordinates, beside the corrected ones (KeepInputPositions).
  static constexpr const char* InputPosition = "InputPosition";
  ///@}

  ///@{
  /// Field arrays: the unit of the coordinates (a string: m, cm or mm), and the totals
  /// the filter adds.
  static constexpr const char* LengthUnit = "LengthUnit";
  /// The unit the file's timestamps are in (s, ms, us or 100ns), the one they are written
  /// back in; TIME_STEPS are seconds whatever it is.
  static constexpr const char* TimeUnit = "TimeUnit";
  /// The C3D file the recording was read from (a string; none for other formats): a C3D
  /// written from the recording is that file with the changed samples replaced.
  static constexpr const char* SourceFile = "SourceFile";
  static constexpr const char* NumberOfTwitches = "NumberOfTwitches";
  static constexpr const char* NumberOfJumps = "NumberOfJumps";
  static constexpr const char* NumberOfCorrectedPoints = "NumberOfCorrectedPoints";
  ///@}

  /// Field array: the keys of the recording's metadata (strings), in the file's order.
  /// The value of each key is the one-value string field array MetadataArrayName(key), so
  /// that ParaView's Information panel shows every key beside its value. (Not named
  /// "Metadata...": see MetadataArrayName.)
  static constexpr const char* MetadataKeys = "RecordingMetadataKeys";

  /// The field array holding the value of metadata `key`: `LengthUnit` for the keys that
  /// give the length unit, else the key itself, but `Key:<key>` for a key that is empty,
  /// named like an array above, starting with "Key:", or starting with "metadata" in any
  /// case (VTK's legacy format, which ParaView uses to move data between processes, would
  /// read such an array's name as its METADATA keyword).
  static std::string MetadataArrayName(const std::string& key);
  static constexpr const char* EscapedKeyPrefix = "Key:";

  /// The metadata of `data`, (key, value) in order; empty without a MetadataKeys array.
  static std::vector<std::pair<std::string, std::string>> Metadata(vtkDataObject* data);

  /// The field arrays that give `metadata` (what Metadata() reads back): MetadataKeys,
  /// then one array per key, but for the length unit's keys (the LengthUnit array says it);
  /// none for no metadata.
  static std::vector<vtkSmartPointer<vtkStringArray>> MetadataArrays(
    const std::vector<std::pair<std::string, std::string>>& metadata);

  /// A one-value string array.
  static vtkSmartPointer<vtkStringArray> TextArray(
    const std::string& name, const std::string& value);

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

  // The points of `data` as doubles, x y z per point, into `xyz` (3 per point).
  static void PointsAsDoubles(vtkPointSet* data, double* xyz);
};

#endif
