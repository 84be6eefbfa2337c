// SPDX-License-Identifier: BSD-3-Clause
// jitter-make-recording OUTPUT POSES JOINTS RATE: a synthetic dirty recording as a table,
// for measurements on recordings too big to commit.
#include "FormatRegistry.h"
#include "JitterError.h"
#include "SyntheticRecording.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 5)
  {
    std::cerr << "usage: jitter-make-recording OUTPUT POSES JOINTS RATE\n";
    return 2;
  }
  try
  {
    jitter::WriteJointTableFile(
      argv[1], jitter_benchmarks::MakeRecording(std::strtoul(argv[2], nullptr, 10),
                 std::strtoul(argv[3], nullptr, 10), std::strtod(argv[4], nullptr), true));
  }
  catch (const jitter::Error& error)
  {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
