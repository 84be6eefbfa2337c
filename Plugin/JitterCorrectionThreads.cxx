// SPDX-License-Identifier: BSD-3-Clause
#include "JitterCorrectionThreads.h"

#include "SmpThreads.h"

void JitterCorrectionThreadsInitialize()
{
  jitter::SmpThreadsScope::SetThreadsWhenSequential(true);
}
