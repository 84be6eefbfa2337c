// SPDX-License-Identifier: BSD-3-Clause
// What the module's algorithms (the reader, the filter, the writer) share to report
// progress and be stopped: a long job's jitter::Progress reports become the algorithm's
// progress events, with a text that names the stage (ParaView shows it beside its
// progress bar), and its abort flag (SetAbortExecute, set by an observer of those events)
// becomes a request to stop. An execution stopped so leaves the algorithm out of date
// (ModifiedTime), so that the next update runs it, and what depends on it, again.
#ifndef JitterExecutionProgress_h
#define JitterExecutionProgress_h

#include "JitterCorrectionFiltersModule.h"
#include "Progress.h"
#include "vtkTimeStamp.h"
#include "vtkType.h"

#include <string>

class vtkAlgorithm;

namespace jitter
{

class JITTERCORRECTIONFILTERS_EXPORT ExecutionProgress
{
public:
  explicit ExecutionProgress(vtkAlgorithm* algorithm);

  // Reports of a stage called `text`: a fraction f of it is the fraction
  // from + f * (to - from) of the execution.
  Progress Stage(const std::string& text, double from, double to) const;
  // Until the returned object goes, the stages' texts stand; then none does, so that the
  // executive's own reports at the end of an execution (and at the start of the next) are
  // not taken for a stage's.
  struct StagesScope
  {
    vtkAlgorithm* Algorithm;
    ~StagesScope();
  };
  StagesScope Stages() const { return StagesScope{ this->Algorithm }; }

  // The execution was cut short (Stopped): its output is not what the properties say.
  // The request to stop is taken, so that the next execution is not stopped by it too
  // (VTK's executives differ in whether they clear the abort flag themselves).
  void MarkStopped();
  // A new execution starts: one stopped before is done again.
  void ClearStopped() { this->Stopped = false; }
  bool WasStopped() const { return this->Stopped; }
  // For the algorithm's GetMTime(): while stopped, newer than anything, so that the
  // pipeline runs it again on the next update.
  vtkMTimeType ModifiedTime();

private:
  vtkAlgorithm* Algorithm;
  bool Stopped = false;
  vtkTimeStamp StoppedTime;
};

} // namespace jitter

#endif
