// SPDX-License-Identifier: BSD-3-Clause
#include "ExecutionProgress.h"

#include "vtkAlgorithm.h"

namespace jitter
{

ExecutionProgress::ExecutionProgress(vtkAlgorithm* algorithm)
  : Algorithm(algorithm)
{
}

Progress ExecutionProgress::Stage(const std::string& text, double from, double to) const
{
  vtkAlgorithm* algorithm = this->Algorithm;
  return Progress(
    [algorithm, text, from, to](double fraction)
    {
      algorithm->SetProgressText(text.c_str());
      algorithm->UpdateProgress(from + fraction * (to - from));
      return algorithm->GetAbortExecute() == 0;
    });
}

ExecutionProgress::StagesScope::~StagesScope()
{
  this->Algorithm->SetProgressText(nullptr);
}

void ExecutionProgress::MarkStopped()
{
  this->Stopped = true;
  this->Algorithm->SetAbortExecute(0);
}

vtkMTimeType ExecutionProgress::ModifiedTime()
{
  if (this->Stopped)
  {
    this->StoppedTime.Modified();
  }
  return this->StoppedTime.GetMTime();
}

} // namespace jitter
