// SPDX-License-Identifier: BSD-3-Clause
#include "ProcessGroup.h"

#include "vtkCommunicator.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <numeric>

namespace jitter
{
namespace parallel
{
namespace
{
// Lengths and offsets of every process's block, from the lengths gathered first.
template<typename T>
std::vector<T> AllGatherBlocks(vtkMultiProcessController* group, const std::vector<T>& local)
{
  const std::vector<vtkIdType> lengths = AllGather(group, static_cast<vtkIdType>(local.size()));
  std::vector<vtkIdType> offsets(lengths.size(), 0);
  std::partial_sum(lengths.begin(), lengths.end() - 1, offsets.begin() + 1);
  std::vector<T> all(static_cast<std::size_t>(offsets.back() + lengths.back()));
  // The receive lengths and offsets are only read, whatever the signature says.
  std::vector<vtkIdType> receiveLengths = lengths;
  group->AllGatherV(local.data(), all.data(), static_cast<vtkIdType>(local.size()),
    receiveLengths.data(), offsets.data());
  return all;
}
} // namespace

vtkMultiProcessController* DistributedGroup(
  vtkMultiProcessController* controller, int piece, int pieces)
{
  if (!controller || pieces <= 1 || controller->GetNumberOfProcesses() != pieces ||
      controller->GetLocalProcessId() != piece)
  {
    return nullptr;
  }
  return controller;
}

void RequestedPiece(vtkInformation* info, int& piece, int& pieces)
{
  vtkInformationIntegerKey* pieceKey = vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER();
  vtkInformationIntegerKey* piecesKey = vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES();
  piece = info && info->Has(pieceKey) ? info->Get(pieceKey) : 0;
  pieces = info && info->Has(piecesKey) ? info->Get(piecesKey) : 1;
}

std::vector<vtkIdType> AllGather(vtkMultiProcessController* group, vtkIdType local)
{
  std::vector<vtkIdType> all(static_cast<std::size_t>(group->GetNumberOfProcesses()));
  group->AllGather(&local, all.data(), 1);
  return all;
}

std::vector<vtkIdType> AllGather(
  vtkMultiProcessController* group, const std::vector<vtkIdType>& local)
{
  return AllGatherBlocks(group, local);
}

std::vector<double> AllGather(vtkMultiProcessController* group, const std::vector<double>& local)
{
  return AllGatherBlocks(group, local);
}

std::vector<std::string> AllGather(
  vtkMultiProcessController* group, const std::vector<std::string>& local)
{
  // Sent as one run of characters, each string ended by a NUL.
  std::vector<char> text;
  for (const std::string& s : local)
  {
    text.insert(text.end(), s.begin(), s.end());
    text.push_back('\0');
  }
  const std::vector<char> all = AllGatherBlocks(group, text);
  std::vector<std::string> strings;
  for (auto begin = all.begin(); begin != all.end();)
  {
    const auto end = std::find(begin, all.end(), '\0');
    strings.emplace_back(begin, end);
    begin = end == all.end() ? end : end + 1;
  }
  return strings;
}

void AllSum(vtkMultiProcessController* group, vtkIdType* values, int count)
{
  std::vector<vtkIdType> local(values, values + count);
  group->AllReduce(local.data(), values, count, vtkCommunicator::SUM_OP);
}

int FirstFailure(vtkMultiProcessController* group, bool failed)
{
  const int processes = group->GetNumberOfProcesses();
  const int mine = failed ? group->GetLocalProcessId() : processes;
  int first = processes;
  group->AllReduce(&mine, &first, 1, vtkCommunicator::MIN_OP);
  return first < processes ? first : -1;
}

vtkIdType Offset(vtkMultiProcessController* group, const std::vector<vtkIdType>& counts)
{
  const auto rank = static_cast<std::size_t>(group->GetLocalProcessId());
  return std::accumulate(
    counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(rank), vtkIdType{ 0 });
}

} // namespace parallel
} // namespace jitter
