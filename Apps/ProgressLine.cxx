// SPDX-License-Identifier: BSD-3-Clause
#include "ProgressLine.h"

#include "vtkAlgorithm.h"

#include <ostream>

void ProgressLine::Start(std::ostream* stream, bool terminal, bool always)
{
  this->Stream = stream;
  this->Terminal = terminal;
  this->Always = always;
  this->Started = std::chrono::steady_clock::now();
}

void ProgressLine::Execute(vtkObject* caller, unsigned long, void* data)
{
  auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
  const char* text = algorithm ? algorithm->GetProgressText() : nullptr;
  if (!this->Stream || !text || !data)
  {
    return; // an execution's start or end before any stage was named
  }
  const double fraction = *static_cast<const double*>(data);
  const int percent = static_cast<int>(fraction * 100.0);
  const bool newStage = this->Stage != text;
  if (!this->Always &&
      std::chrono::steady_clock::now() - this->Started < std::chrono::milliseconds(1000))
  {
    return;
  }
  if (this->Terminal)
  {
    if (newStage || percent != this->Percent)
    {
      // Written whole, then the rest of the line wiped: no flicker, no leftover characters.
      *this->Stream << '\r' << text << ' ' << percent << "%\x1b[K" << std::flush;
      this->Shown = true;
    }
  }
  else if (newStage || percent / 10 > this->Percent / 10)
  {
    *this->Stream << text << ": " << (percent / 10) * 10 << "%\n" << std::flush;
  }
  this->Stage = text;
  this->Percent = percent;
}

void ProgressLine::Finish()
{
  if (this->Shown)
  {
    *this->Stream << "\r\x1b[K" << std::flush;
    this->Shown = false;
  }
  this->Stream = nullptr;
}
