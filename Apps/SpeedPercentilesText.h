// SPDX-License-Identifier: BSD-3-Clause
// The filter's speed percentiles (its output port 2) as jitter-correct --speed-percentiles
// writes them: a tab-separated table, one row per joint, named in a Joint column so that
// the file, its VelocityThreshold column edited, is a --joint-parameters file.
#ifndef SpeedPercentilesText_h
#define SpeedPercentilesText_h

#include <string>

class vtkTable;

// Numbers as the shortest text that reads back to the same double ("nan" for a joint
// without a measured step).
std::string SpeedPercentilesText(vtkTable* speeds);

#endif
