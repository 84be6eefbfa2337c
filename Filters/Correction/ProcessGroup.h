// SPDX-License-Identifier: BSD-3-Clause
// The processes of a distributed pipeline (piece r of N on MPI rank r of N) and the
// collective steps the filter and the writer take together. Every function taking a group
// is collective: each process of the group calls it, in the same order, or they all wait.
#ifndef jitter_ProcessGroup_h
#define jitter_ProcessGroup_h

#include "JitterCorrectionFiltersModule.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkInformation;
class vtkMultiProcessController;

namespace jitter
{
namespace parallel
{

// The controller through which the processes share their results, or null when piece
// `piece` of `pieces` is not one piece per process of `controller`: a serial run, or
// pieces streamed one after another.
JITTERCORRECTIONFILTERS_EXPORT vtkMultiProcessController* DistributedGroup(
  vtkMultiProcessController* controller, int piece, int pieces);

// The piece an output is asked for: (UPDATE_PIECE_NUMBER, UPDATE_NUMBER_OF_PIECES), or
// (0, 1) when the request names none.
JITTERCORRECTIONFILTERS_EXPORT void RequestedPiece(vtkInformation* info, int& piece, int& pieces);

// Every process's value, in rank order.
JITTERCORRECTIONFILTERS_EXPORT std::vector<vtkIdType> AllGather(
  vtkMultiProcessController* group, vtkIdType local);

// Every process's values one after another, in rank order.
JITTERCORRECTIONFILTERS_EXPORT std::vector<vtkIdType> AllGather(
  vtkMultiProcessController* group, const std::vector<vtkIdType>& local);
JITTERCORRECTIONFILTERS_EXPORT std::vector<double> AllGather(
  vtkMultiProcessController* group, const std::vector<double>& local);
JITTERCORRECTIONFILTERS_EXPORT std::vector<std::string> AllGather(
  vtkMultiProcessController* group, const std::vector<std::string>& local);

// Sums `values` over the processes, in place on every process.
JITTERCORRECTIONFILTERS_EXPORT void AllSum(
  vtkMultiProcessController* group, vtkIdType* values, int count);

// The lowest rank for which `failed` is true, or -1 when none failed.
JITTERCORRECTIONFILTERS_EXPORT int FirstFailure(vtkMultiProcessController* group, bool failed);

// The sum of the counts of the processes before this one: where its block starts.
JITTERCORRECTIONFILTERS_EXPORT vtkIdType Offset(
  vtkMultiProcessController* group, const std::vector<vtkIdType>& counts);

} // namespace parallel
} // namespace jitter

#endif
