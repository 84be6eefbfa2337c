// SPDX-License-Identifier: BSD-3-Clause
// A temporal source that counts its executions, and an observer that keeps the messages
// an algorithm reports: what the pipeline tests need to see how often upstream runs and
// what the user is told.
#ifndef PipelineTestUtilities_h
#define PipelineTestUtilities_h

#include "GoldenCases.h"
#include "vtkCommand.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>
#include <vector>

namespace jitter_testing
{

// One point per joint, one time step per pose; point j of step p at Positions[p][j].
class CountingJointSource : public vtkPolyDataAlgorithm
{
public:
  static CountingJointSource* New();
  vtkTypeMacro(CountingJointSource, vtkPolyDataAlgorithm);

  std::vector<double> Times;
  std::vector<double> Positions; // pose-major, 3 per joint
  std::size_t Joints = 0;
  int Executions = 0;
  // Test knobs for bad or unusual input.
  std::size_t DropPointAtStep = static_cast<std::size_t>(-1);
  bool FloatPoints = false;
  bool VaryingPointArray = false;
  std::string LengthUnit; // adds the LengthUnit field array when not empty

protected:
  CountingJointSource();
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

// The filter's properties set to a golden case's parameters; false for a method it does
// not know. The methods as the reference toolbox spells them, by value: interp1d_linear
// and interp1d_cubic are the linear and cubic methods.
bool ConfigureForCase(vtkAlgorithm* jitterCorrectionFilter, const GoldenCase& c);

// A file read by vtkJointSequenceReader and corrected by the filter with a golden case's
// parameters, every time step in turn: the corrected coordinates, pose-major, the time
// steps, and the totals of the last step (-1 when none came).
struct CorrectedFile
{
  std::vector<double> Positions;
  std::vector<double> Times;
  vtkIdType Jumps = -1;
  vtkIdType Twitches = -1;
  vtkIdType Points = -1;
};
CorrectedFile CorrectFile(const std::string& path, const GoldenCase& c);

// Counts the events it observes: an algorithm's StartEvent, its executions.
class ExecutionCounter : public vtkCommand
{
public:
  static ExecutionCounter* New() { return new ExecutionCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  std::string AllErrors() const;
};

} // namespace jitter_testing

#endif
