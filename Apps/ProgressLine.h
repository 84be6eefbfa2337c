// SPDX-License-Identifier: BSD-3-Clause
// jitter-correct's progress on stderr: the stage the pipeline's algorithms name in their
// progress text ("Reading walk.tsv", "Correcting jitter", "Writing out.tsv") and how far it
// is. On a terminal, one line rewritten in place, shown only once the work has taken about a
// second (a short job prints what it always printed) and wiped at the end; elsewhere, when
// asked for, a line per tenth of each stage, so that a log shows how far a job went.
#ifndef ProgressLine_h
#define ProgressLine_h

#include "vtkCommand.h"

#include <chrono>
#include <iosfwd>
#include <string>

class ProgressLine : public vtkCommand
{
public:
  static ProgressLine* New() { return new ProgressLine; }

  // `terminal`: the stream is one (rewrite in place); `always`: from the start, not after a
  // second.
  void Start(std::ostream* stream, bool terminal, bool always);
  void Execute(vtkObject* caller, unsigned long event, void* data) override;
  // Wipes the line on a terminal, before anything else is printed.
  void Finish();

private:
  std::ostream* Stream = nullptr;
  bool Terminal = false;
  bool Always = false;
  bool Shown = false; // something is on the terminal's line
  std::chrono::steady_clock::time_point Started;
  std::string Stage;
  int Percent = -1;
};

#endif
