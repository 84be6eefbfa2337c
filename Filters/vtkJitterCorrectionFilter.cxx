// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJitterCorrectionFilter.h"

#include "JitterCorrector.h"
#include "JitterError.h"
#include "JointTable.h"
#include "ProcessGroup.h"
#include "TimeSteps.h"
#include "vtkJointRecordingKeys.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkJitterCorrectionFilter);

namespace
{
const char* const ArtifactTypeName = "ArtifactType";
const char* const SpeedName = "Speed";
const char* const MissingName = "Missing";

// Arrays this filter computes; an input array of the same name (from an earlier run of the
// filter) is replaced, not passed through.
bool IsComputedArray(const char* name)
{
  return name && (std::strcmp(name, ArtifactTypeName) == 0 || std::strcmp(name, SpeedName) == 0 ||
                   std::strcmp(name, MissingName) == 0);
}

std::string TimeText(double t)
{
  std::ostringstream s;
  s.precision(17);
  s << t;
  return s.str();
}

// Whatever the threads or processes did first, the table lists events in pose, then
// joint, order.
void SortEvents(std::vector<jitter::Event>& events)
{
  std::sort(events.begin(), events.end(),
    [](const jitter::Event& a, const jitter::Event& b)
    { return a.FirstPose != b.FirstPose ? a.FirstPose < b.FirstPose : a.Joint < b.Joint; });
}

// The events of one block of joints, in pose then joint order, as a correction run lists
// them.
struct EventRun
{
  vtkIdType FirstJoint = 0;
  std::vector<jitter::Event> Events;
};

// The runs of disjoint blocks of joints merged into pose, then joint, order: in the order
// of their joints, a stable merge by pose keeps the joint order within a pose. Linear in
// the events for the few runs there are (two per thread), where sorting the concatenation
// would not be.
std::vector<jitter::Event> MergeRuns(std::vector<EventRun>& runs)
{
  std::sort(runs.begin(), runs.end(),
    [](const EventRun& a, const EventRun& b) { return a.FirstJoint < b.FirstJoint; });
  std::size_t total = 0;
  for (const EventRun& run : runs)
  {
    total += run.Events.size();
  }
  std::vector<jitter::Event> merged;
  merged.reserve(total);
  std::vector<std::size_t> next(runs.size(), 0);
  while (merged.size() < total)
  {
    std::size_t pick = runs.size();
    for (std::size_t r = 0; r < runs.size(); ++r)
    {
      if (next[r] < runs[r].Events.size() &&
          (pick == runs.size() ||
            runs[r].Events[next[r]].FirstPose < runs[pick].Events[next[pick]].FirstPose))
      {
        pick = r;
      }
    }
    merged.push_back(runs[pick].Events[next[pick]++]);
  }
  return merged;
}

vtkSmartPointer<vtkIdTypeArray> CountArray(const char* name, std::size_t value)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->InsertNextValue(static_cast<vtkIdType>(value));
  return array;
}
} // namespace

struct vtkJitterCorrectionFilter::Internals
{
  // What upstream announced.
  bool Temporal = false;
  std::vector<double> Times;
  std::string TimesError;
  vtkExecutive* Upstream = nullptr;
  vtkMTimeType UpstreamMTime = 0;
  int Piece = 0; // the piece of the recording the input holds
  int Pieces = 1;

  // The whole input, gathered one time step per upstream execution.
  bool Pulling = false;
  bool InputReady = false;
  std::size_t NextStep = 0;
  double LastPulledTime = 0.0;
  std::string InputError;
  vtkIdType Joints = 0;
  bool WholeRecordingTaken = false; // every step came with the first (vtkJointRecordingKeys)
  // Pose-major, 3 per joint; an array, so that the corrected recording can be handed on
  // whole to the writer (vtkJointRecordingKeys) without a copy.
  vtkSmartPointer<vtkDoubleArray> Positions;
  double* PositionData() const
  {
    return this->Positions ? this->Positions->GetPointer(0) : nullptr;
  }
  vtkSmartPointer<vtkPolyData> Structure; // first step: cells, cell and field data
  std::string UnitFromData;               // the input's LengthUnit field array, if any
  struct PointArray
  {
    vtkSmartPointer<vtkAbstractArray> FirstStep;
    vtkSmartPointer<vtkAbstractArray> Stacked; // every step's tuples, once they differ
  };
  std::vector<PointArray> PointArrays;

  // The correction of the whole recording, made in place in Positions. The originals of
  // the changed samples are in the upstream array the recording was taken from, when it
  // came whole (Source, holding this process's joints from SourceFirst of SourceTotal per
  // pose), or else in Undo: no second copy of the recording is kept.
  std::string ResultError;
  std::vector<std::uint8_t> Labels;
  std::vector<std::uint8_t> Missing;
  jitter::UndoLog Undo;
  vtkSmartPointer<vtkDoubleArray> Source;
  std::size_t SourceFirst = 0;
  std::size_t SourceTotal = 0;
  double MetresPerUnit = 1.0;

  // What the output reports of the whole recording: when the input is distributed, the
  // figures of every process's joints, with their indices in the whole recording.
  bool Settled = false; // result or error known for the kept input and the properties
  vtkMTimeType SettledMTime = 0;
  std::vector<jitter::Event> Events;    // in pose order, then joint order
  std::vector<std::string> Names;       // of every joint of the recording
  vtkSmartPointer<vtkTable> EventTable; // what output port 1 shows
  vtkIdType JointOffset = 0;            // of this process's first joint in the recording
  jitter::Counts Totals;

  // Positions hold the input again. A correction changes only the samples it labels
  // twitch, jump or held, so those are copied back from the source; copying an original
  // over an original is harmless, so this may run twice.
  void RestoreInput()
  {
    if (!this->Positions)
    {
      return;
    }
    if (!this->Source)
    {
      this->Undo.Restore(this->PositionData());
      return;
    }
    const auto joints = static_cast<std::size_t>(this->Joints);
    const std::size_t poses = this->Times.size();
    if (this->Labels.size() != poses * joints)
    {
      return; // no correction has labelled anything yet
    }
    const double* source = this->Source->GetPointer(0);
    double* target = this->PositionData();
    for (std::size_t p = 0; p < poses; ++p)
    {
      for (std::size_t j = 0; j < joints; ++j)
      {
        const std::size_t i = p * joints + j;
        const auto label = static_cast<jitter::Label>(this->Labels[i]);
        if (label == jitter::Label::Twitch || label == jitter::Label::Jump ||
            label == jitter::Label::Held)
        {
          std::copy_n(
            source + (p * this->SourceTotal + this->SourceFirst + j) * 3, 3, target + i * 3);
        }
      }
    }
  }

  void ForgetInput()
  {
    this->Pulling = false;
    this->InputReady = false;
    this->NextStep = 0;
    this->InputError.clear();
    this->WholeRecordingTaken = false;
    this->Positions = nullptr; // a new array next time: a consumer may still hold this one
    this->Undo = jitter::UndoLog();
    this->Source = nullptr;
    this->Events.clear();
    this->Labels.clear();
    this->Missing.clear();
    this->PointArrays.clear();
    this->Structure = nullptr;
    this->UnitFromData.clear();
    this->Settled = false;
  }

  void FailInput(const std::string& why)
  {
    this->ForgetInput();
    this->InputError = why;
  }

  std::string StepText(std::size_t step) const
  {
    return "time step " + std::to_string(step) + " (t = " + TimeText(this->Times[step]) + " s)";
  }

  // The names of the joints this process holds: the JointName point array, or Joint<i>
  // (i counted from `offset`, the index of the first of them in the whole recording).
  std::vector<std::string> LocalNames(vtkIdType offset) const
  {
    vtkStringArray* names = nullptr;
    for (const auto& entry : this->PointArrays)
    {
      if (std::strcmp(entry.FirstStep->GetName(), "JointName") == 0)
      {
        names = vtkStringArray::SafeDownCast(entry.FirstStep);
      }
    }
    std::vector<std::string> local;
    for (vtkIdType j = 0; j < this->Joints; ++j)
    {
      local.push_back(names && j < names->GetNumberOfValues()
                        ? names->GetValue(j)
                        : "Joint" + std::to_string(offset + j));
    }
    return local;
  }

  // Copies one time step of the input into the gathered recording; false on bad input.
  // A piece of a distributed recording may hold no joints at all.
  bool Gather(vtkPolyData* input, std::size_t step, bool emptyAllowed)
  {
    const std::size_t poses = this->Times.size();
    const vtkIdType points = input ? input->GetNumberOfPoints() : 0;
    if (step == 0)
    {
      if (points == 0 && !emptyAllowed)
      {
        this->FailInput("the input has no points (joints) at " + this->StepText(0));
        return false;
      }
      this->Joints = points;
      const auto samples = static_cast<vtkIdType>(poses) * points;
      this->Positions = vtkSmartPointer<vtkDoubleArray>::New();
      this->Positions->SetNumberOfComponents(3);
      this->Positions->SetNumberOfTuples(samples);
      if (this->Positions->GetNumberOfTuples() != samples)
      {
        this->FailInput("not enough memory to keep the recording");
        return false;
      }
      this->Structure = vtkSmartPointer<vtkPolyData>::New();
      if (!input)
      {
        return true;
      }
      this->Structure->CopyStructure(input);
      this->Structure->GetCellData()->ShallowCopy(input->GetCellData());
      this->Structure->GetFieldData()->ShallowCopy(input->GetFieldData());
      if (auto* unit =
            vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("LengthUnit")))
      {
        this->UnitFromData = unit->GetNumberOfValues() > 0 ? unit->GetValue(0) : "";
      }
      vtkPointData* pd = input->GetPointData();
      for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
      {
        vtkAbstractArray* array = pd->GetAbstractArray(a);
        if (array && array->GetName() && !IsComputedArray(array->GetName()))
        {
          this->PointArrays.push_back({ array, nullptr });
        }
      }
    }
    else if (points != this->Joints)
    {
      this->FailInput("the number of points changes from " + std::to_string(this->Joints) + " at " +
                      this->StepText(0) + " to " + std::to_string(points) + " at " +
                      this->StepText(step) + "; every time step must hold the same joints");
      return false;
    }
    if (points == 0)
    {
      return true;
    }

    // The whole recording may come with the first step: then it is taken at once.
    int first = 0;
    int total = 0;
    if (step == 0)
    {
      if (vtkDoubleArray* all =
            vtkJointRecordingKeys::Find(input, static_cast<long long>(poses), points, first, total))
      {
        const double* source = all->GetPointer(0);
        double* target = this->PositionData();
        const auto stride = static_cast<std::size_t>(total) * 3;
        const auto width = static_cast<std::size_t>(points) * 3;
        for (std::size_t p = 0; p < poses; ++p)
        {
          std::copy_n(
            source + p * stride + static_cast<std::size_t>(first) * 3, width, target + p * width);
        }
        this->WholeRecordingTaken = true;
        this->Source = all;
        this->SourceFirst = static_cast<std::size_t>(first);
        this->SourceTotal = static_cast<std::size_t>(total);
        return true;
      }
    }

    double* target = this->PositionData() + step * static_cast<std::size_t>(points) * 3;
    vtkDataArray* coordinates = input->GetPoints()->GetData();
    if (auto* doubles = vtkDoubleArray::SafeDownCast(coordinates))
    {
      std::copy_n(doubles->GetPointer(0), points * 3, target);
    }
    else
    {
      for (vtkIdType p = 0; p < points; ++p)
      {
        coordinates->GetTuple(p, target + 3 * p);
      }
    }

    if (step > 0)
    {
      for (auto& entry : this->PointArrays)
      {
        vtkAbstractArray* array =
          input->GetPointData()->GetAbstractArray(entry.FirstStep->GetName());
        if (array == entry.FirstStep.GetPointer())
        {
          continue; // the same array object at every step: kept once
        }
        if (!array || array->GetNumberOfComponents() != entry.FirstStep->GetNumberOfComponents() ||
            array->GetDataType() != entry.FirstStep->GetDataType())
        {
          this->FailInput(std::string("the point array '") + entry.FirstStep->GetName() +
                          "' is missing or changes type at " + this->StepText(step));
          return false;
        }
        if (!entry.Stacked)
        {
          entry.Stacked.TakeReference(entry.FirstStep->NewInstance());
          entry.Stacked->SetName(entry.FirstStep->GetName());
          entry.Stacked->SetNumberOfComponents(entry.FirstStep->GetNumberOfComponents());
          entry.Stacked->SetNumberOfTuples(static_cast<vtkIdType>(poses) * points);
          for (std::size_t s = 0; s < step; ++s)
          {
            entry.Stacked->InsertTuples(
              static_cast<vtkIdType>(s) * points, points, 0, entry.FirstStep);
          }
        }
        entry.Stacked->InsertTuples(static_cast<vtkIdType>(step) * points, points, 0, array);
      }
    }
    return true;
  }
};

//------------------------------------------------------------------------------
vtkJitterCorrectionFilter::vtkJitterCorrectionFilter()
  : Controller(vtkMultiProcessController::GetGlobalController())
  , Internal(new Internals)
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::SetController(vtkMultiProcessController* controller)
{
  if (this->Controller != controller)
  {
    this->Controller = controller;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMultiProcessController* vtkJitterCorrectionFilter::GetController()
{
  return this->Controller;
}

//------------------------------------------------------------------------------
int vtkJitterCorrectionFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
vtkJitterCorrectionFilter::~vtkJitterCorrectionFilter() = default;

//------------------------------------------------------------------------------
int vtkJitterCorrectionFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  Internals& internal = *this->Internal;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformationDoubleVectorKey* stepsKey = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  std::vector<double> times;
  if (inInfo->Has(stepsKey))
  {
    const double* steps = inInfo->Get(stepsKey);
    times.assign(steps, steps + inInfo->Length(stepsKey));
  }

  // Called whenever this filter or anything upstream changed: find out which, so that a
  // property change recomputes from the kept input and an upstream change pulls it again.
  vtkExecutive* upstream = this->GetInputExecutive(0, 0);
  auto* pipeline = vtkDemandDrivenPipeline::SafeDownCast(upstream);
  const vtkMTimeType upstreamMTime = pipeline ? pipeline->GetPipelineMTime() : 0;
  if (upstream != internal.Upstream || upstreamMTime != internal.UpstreamMTime ||
      times != internal.Times)
  {
    internal.ForgetInput();
    internal.Upstream = upstream;
    internal.UpstreamMTime = upstreamMTime;
  }
  internal.Times = std::move(times);
  internal.Temporal = internal.Times.size() >= 2;
  internal.TimesError = internal.Temporal
                          ? jitter::ValidateTimes(internal.Times.data(), internal.Times.size())
                          : std::string();
  return 1;
}

//------------------------------------------------------------------------------
int vtkJitterCorrectionFilter::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  // The executive has passed the piece request on upstream; a different piece is a
  // different input.
  const int port = std::max(0, request->Get(vtkExecutive::FROM_OUTPUT_PORT()));
  int piece = 0;
  int pieces = 1;
  jitter::parallel::RequestedPiece(outputVector->GetInformationObject(port), piece, pieces);
  if (piece != internal.Piece || pieces != internal.Pieces)
  {
    internal.ForgetInput();
    internal.Piece = piece;
    internal.Pieces = pieces;
  }
  if (!internal.Temporal || !internal.TimesError.empty())
  {
    return 1; // the request goes upstream as it came
  }
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!internal.InputReady && internal.InputError.empty())
  {
    internal.Pulling = true;
    internal.LastPulledTime = internal.Times[internal.NextStep];
  }
  // Once the whole input is kept, ask upstream for the step it already holds, so that it
  // does not execute again.
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), internal.LastPulledTime);
  return 1;
}

//------------------------------------------------------------------------------
int vtkJitterCorrectionFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (vtkTable* events = vtkTable::GetData(outputVector, 1))
  {
    events->Initialize(); // filled again below unless the input is refused
  }

  if (!internal.Temporal)
  {
    vtkWarningMacro("The input has a single time step: there is no motion to correct, so it "
                    "passes through unchanged.");
    output->ShallowCopy(input);
    return 1;
  }
  if (!internal.TimesError.empty())
  {
    vtkErrorMacro("Invalid input time steps: " << internal.TimesError);
    output->Initialize();
    return 1;
  }

  // Collective steps below are taken by every process at the same point: pulling the input
  // involves none, so a process that stops early on bad input simply waits for the others.
  vtkMultiProcessController* group =
    jitter::parallel::DistributedGroup(this->Controller, internal.Piece, internal.Pieces);
  if (internal.Pulling)
  {
    const std::size_t step = internal.NextStep;
    if (internal.Gather(input, step, group != nullptr) && !internal.WholeRecordingTaken &&
        ++internal.NextStep < internal.Times.size())
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      return 1;
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    internal.Pulling = false;
    internal.InputReady = internal.InputError.empty();
    internal.Settled = false;
  }

  if (!internal.Settled || this->GetMTime() > internal.SettledMTime)
  {
    internal.ResultError.clear();
    if (internal.InputError.empty())
    {
      this->Correct();
    }
    this->Share(group);
    internal.Settled = true;
    internal.SettledMTime = this->GetMTime();
    // The table does not change with time: made once, then handed out by reference.
    internal.EventTable = vtkSmartPointer<vtkTable>::New();
    if (internal.InputError.empty() && internal.ResultError.empty())
    {
      this->FillEvents(internal.EventTable);
    }
  }
  if (!internal.InputError.empty())
  {
    vtkErrorMacro("Invalid input: " << internal.InputError);
    output->Initialize();
    return 1;
  }
  if (!internal.ResultError.empty())
  {
    vtkErrorMacro(<< internal.ResultError);
    output->Initialize();
    return 1;
  }

  double requested = internal.Times.front();
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    requested = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  this->FillOutput(jitter::StepAtTime(internal.Times, requested), output);
  if (vtkTable* events = vtkTable::GetData(outputVector, 1))
  {
    events->ShallowCopy(internal.EventTable);
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), requested);
  return 1;
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::Correct()
{
  Internals& internal = *this->Internal;
  internal.ResultError.clear();

  jitter::Parameters parameters;
  parameters.VelocityThreshold = this->VelocityThreshold;
  parameters.Window = this->Window;
  parameters.CorrectTwitches = this->CorrectTwitches != 0;
  parameters.CorrectJumps = this->CorrectJumps != 0;
  if (this->WindowUnit < POSES || this->WindowUnit > MILLISECONDS)
  {
    internal.ResultError = "WindowUnit must be 0 (Poses), 1 (Seconds) or 2 (Milliseconds), got " +
                           std::to_string(this->WindowUnit);
    return;
  }
  parameters.Unit = static_cast<jitter::WindowUnit>(this->WindowUnit);
  if (this->InterpolationMethod < DEFAULT || this->InterpolationMethod > AKIMA)
  {
    internal.ResultError = "InterpolationMethod must be 0 (Default), 1 (Linear), 2 (Cubic), "
                           "3 (PCHIP) or 4 (Akima), got " +
                           std::to_string(this->InterpolationMethod);
    return;
  }
  parameters.InterpolationMethod = static_cast<jitter::Method>(this->InterpolationMethod);
  parameters.TreatZerosAsMissing = this->TreatZerosAsMissing != 0;
  switch (this->LengthUnit)
  {
    case AUTO:
      if (internal.UnitFromData.empty())
      {
        parameters.MetresPerUnit = 1.0;
      }
      else if ((parameters.MetresPerUnit = jitter::MetresPerUnit(internal.UnitFromData)) == 0.0)
      {
        internal.ResultError = "the input's LengthUnit field data is '" + internal.UnitFromData +
                               "', not one of m, cm or mm; set LengthUnit explicitly";
        return;
      }
      break;
    case METERS:
      parameters.MetresPerUnit = 1.0;
      break;
    case CENTIMETERS:
      parameters.MetresPerUnit = 0.01;
      break;
    case MILLIMETERS:
      parameters.MetresPerUnit = 0.001;
      break;
    default:
      internal.ResultError =
        "LengthUnit must be 0 (Auto), 1 (Meters), 2 (Centimeters) or 3 (Millimeters), got " +
        std::to_string(this->LengthUnit);
      return;
  }

  internal.RestoreInput(); // a previous correction is undone first
  const std::size_t poses = internal.Times.size();
  const std::size_t joints = static_cast<std::size_t>(internal.Joints);
  vtkSMPThreadLocal<jitter::UndoLog> undo;
  try
  {
    const jitter::InPlaceCorrection correction(internal.Times.data(), poses, joints, parameters);
    internal.Labels.assign(poses * joints, 0);
    internal.Missing.assign(poses * joints, 0);
    internal.MetresPerUnit = parameters.MetresPerUnit;
    // Joints are independent: blocks of them are corrected on as many threads as the SMP
    // backend offers; the result is the same whatever the number of threads.
    vtkSMPThreadLocal<jitter::Counts> counts;
    vtkSMPThreadLocal<std::vector<EventRun>> events;
    const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    const vtkIdType grain = std::max<vtkIdType>(1, internal.Joints / (2 * threads));
    vtkSMPTools::For(0, internal.Joints, grain,
      [&](vtkIdType begin, vtkIdType end)
      {
        EventRun& run = events.Local().emplace_back();
        run.FirstJoint = begin;
        const jitter::Counts c = correction.Run(internal.PositionData(), internal.Labels.data(),
          internal.Missing.data(), static_cast<std::size_t>(begin), static_cast<std::size_t>(end),
          internal.Source ? nullptr : &undo.Local(), &run.Events);
        jitter::Counts& total = counts.Local();
        total.Twitches += c.Twitches;
        total.Jumps += c.Jumps;
        total.CorrectedPoints += c.CorrectedPoints;
      });
    internal.Totals = jitter::Counts{};
    for (const jitter::Counts& c : counts)
    {
      internal.Totals.Twitches += c.Twitches;
      internal.Totals.Jumps += c.Jumps;
      internal.Totals.CorrectedPoints += c.CorrectedPoints;
    }
    for (jitter::UndoLog& entries : undo)
    {
      internal.Undo.Take(entries);
    }
    std::vector<EventRun> runs;
    for (std::vector<EventRun>& local : events)
    {
      std::move(local.begin(), local.end(), std::back_inserter(runs));
      local.clear();
    }
    internal.Events = MergeRuns(runs);
    ++this->NumberOfCorrections;
  }
  catch (const jitter::Error& error)
  {
    internal.ResultError = error.what();
  }
  catch (const std::bad_alloc&)
  {
    // Whatever was changed before memory ran out is put back: the kept input stays whole.
    for (jitter::UndoLog& entries : undo)
    {
      entries.Restore(internal.PositionData());
    }
    internal.RestoreInput();
    internal.ResultError = "not enough memory to correct the recording";
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::Share(vtkMultiProcessController* group)
{
  Internals& internal = *this->Internal;
  const bool failed = !internal.InputError.empty() || !internal.ResultError.empty();
  if (!group)
  {
    if (!failed)
    {
      internal.Names = internal.LocalNames(0);
      internal.JointOffset = 0;
    }
    return;
  }

  // A recording is corrected whole or not at all: figures of some pieces only would be
  // wrong totals.
  const int firstFailure = jitter::parallel::FirstFailure(group, failed);
  if (firstFailure >= 0)
  {
    if (!failed)
    {
      internal.ResultError =
        "process " + std::to_string(firstFailure) +
        " could not correct its joints (see its error), so the recording is left uncorrected";
    }
    return;
  }

  const std::vector<vtkIdType> joints = jitter::parallel::AllGather(group, internal.Joints);
  const vtkIdType offset = jitter::parallel::Offset(group, joints);
  internal.JointOffset = offset;
  internal.Names = jitter::parallel::AllGather(group, internal.LocalNames(offset));

  vtkIdType totals[3] = { static_cast<vtkIdType>(internal.Totals.Twitches),
    static_cast<vtkIdType>(internal.Totals.Jumps),
    static_cast<vtkIdType>(internal.Totals.CorrectedPoints) };
  jitter::parallel::AllSum(group, totals, 3);
  internal.Totals.Twitches = static_cast<std::size_t>(totals[0]);
  internal.Totals.Jumps = static_cast<std::size_t>(totals[1]);
  internal.Totals.CorrectedPoints = static_cast<std::size_t>(totals[2]);

  constexpr std::size_t fields = 4; // joint, type, first pose, last pose
  std::vector<vtkIdType> integers;
  std::vector<double> peaks;
  for (const jitter::Event& e : internal.Events)
  {
    integers.insert(
      integers.end(), { offset + static_cast<vtkIdType>(e.Joint), static_cast<vtkIdType>(e.Type),
                        static_cast<vtkIdType>(e.FirstPose), static_cast<vtkIdType>(e.LastPose) });
    peaks.push_back(e.PeakSpeed);
  }
  integers = jitter::parallel::AllGather(group, integers);
  peaks = jitter::parallel::AllGather(group, peaks);
  internal.Events.resize(peaks.size());
  for (std::size_t i = 0; i < peaks.size(); ++i)
  {
    jitter::Event& e = internal.Events[i];
    e.Joint = static_cast<std::size_t>(integers[i * fields]);
    e.Type = static_cast<jitter::Label>(integers[i * fields + 1]);
    e.FirstPose = static_cast<std::size_t>(integers[i * fields + 2]);
    e.LastPose = static_cast<std::size_t>(integers[i * fields + 3]);
    e.PeakSpeed = peaks[i];
  }
  SortEvents(internal.Events);
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::FillOutput(std::size_t step, vtkPolyData* output)
{
  Internals& internal = *this->Internal;
  const vtkIdType joints = internal.Joints;
  const std::size_t first = step * static_cast<std::size_t>(joints);

  output->Initialize();
  output->CopyStructure(internal.Structure);
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(joints);
  std::copy_n(internal.PositionData() + first * 3, joints * 3, coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  output->SetPoints(points);

  vtkPointData* pd = output->GetPointData();
  for (const auto& entry : internal.PointArrays)
  {
    if (!entry.Stacked)
    {
      pd->AddArray(entry.FirstStep);
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> slice;
    slice.TakeReference(entry.Stacked->NewInstance());
    slice->SetName(entry.Stacked->GetName());
    slice->SetNumberOfComponents(entry.Stacked->GetNumberOfComponents());
    slice->SetNumberOfTuples(joints);
    slice->InsertTuples(0, joints, static_cast<vtkIdType>(first), entry.Stacked);
    pd->AddArray(slice);
  }

  auto labels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  labels->SetName(ArtifactTypeName);
  labels->SetNumberOfTuples(joints);
  std::copy_n(internal.Labels.data() + first, joints, labels->GetPointer(0));
  pd->AddArray(labels);
  // Active scalars: ParaView colours the corrected skeleton by what was done to each joint.
  pd->SetActiveScalars(ArtifactTypeName);
  auto speeds = vtkSmartPointer<vtkDoubleArray>::New();
  speeds->SetName(SpeedName);
  speeds->SetNumberOfTuples(joints);
  // Speeds are derived per step on request: keeping them for every sample would cost as
  // much memory as the coordinates.
  jitter::ComputeSpeeds(internal.Times.data(), static_cast<std::size_t>(joints),
    internal.PositionData(), internal.Missing.data(), internal.MetresPerUnit, step,
    speeds->GetPointer(0));
  pd->AddArray(speeds);
  auto missing = vtkSmartPointer<vtkUnsignedCharArray>::New();
  missing->SetName(MissingName);
  missing->SetNumberOfTuples(joints);
  std::copy_n(internal.Missing.data() + first, joints, missing->GetPointer(0));
  pd->AddArray(missing);

  output->GetCellData()->ShallowCopy(internal.Structure->GetCellData());
  vtkFieldData* fd = output->GetFieldData();
  fd->ShallowCopy(internal.Structure->GetFieldData());
  const jitter::Counts& totals = internal.Totals;
  fd->AddArray(CountArray("NumberOfTwitches", totals.Twitches));
  fd->AddArray(CountArray("NumberOfJumps", totals.Jumps));
  fd->AddArray(CountArray("NumberOfCorrectedPoints", totals.CorrectedPoints));
  // Every corrected step, for a consumer that needs them all (the writer).
  if (internal.Positions)
  {
    vtkJointRecordingKeys::Attach(output, internal.Positions,
      static_cast<int>(internal.JointOffset), static_cast<int>(internal.JointOffset + joints),
      static_cast<int>(internal.Names.size()));
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::FillEvents(vtkTable* table)
{
  Internals& internal = *this->Internal;
  if (!table)
  {
    return;
  }
  table->Initialize();
  const auto rows = static_cast<vtkIdType>(internal.Events.size());
  auto column = [&](auto array, const char* name)
  {
    array->SetName(name);
    array->SetNumberOfTuples(rows);
    table->AddColumn(array);
    return array;
  };
  auto joint = column(vtkSmartPointer<vtkIdTypeArray>::New(), "Joint");
  auto jointName = column(vtkSmartPointer<vtkStringArray>::New(), "JointName");
  auto type = column(vtkSmartPointer<vtkStringArray>::New(), "Type");
  auto firstPose = column(vtkSmartPointer<vtkIdTypeArray>::New(), "FirstPose");
  auto lastPose = column(vtkSmartPointer<vtkIdTypeArray>::New(), "LastPose");
  auto startTime = column(vtkSmartPointer<vtkDoubleArray>::New(), "StartTime");
  auto endTime = column(vtkSmartPointer<vtkDoubleArray>::New(), "EndTime");
  auto peakSpeed = column(vtkSmartPointer<vtkDoubleArray>::New(), "PeakSpeed");
  for (vtkIdType r = 0; r < rows; ++r)
  {
    const jitter::Event& e = internal.Events[static_cast<std::size_t>(r)];
    const auto j = static_cast<vtkIdType>(e.Joint);
    joint->SetValue(r, j);
    jointName->SetValue(r, e.Joint < internal.Names.size() ? internal.Names[e.Joint] : "");
    switch (e.Type)
    {
      case jitter::Label::Twitch:
        type->SetValue(r, "twitch");
        break;
      case jitter::Label::Jump:
        type->SetValue(r, "jump");
        break;
      case jitter::Label::Held:
        type->SetValue(r, "held");
        break;
      default:
        type->SetValue(r, "detected");
        break;
    }
    firstPose->SetValue(r, static_cast<vtkIdType>(e.FirstPose));
    lastPose->SetValue(r, static_cast<vtkIdType>(e.LastPose));
    startTime->SetValue(r, internal.Times[e.FirstPose]);
    endTime->SetValue(r, internal.Times[e.LastPose]);
    peakSpeed->SetValue(r, e.PeakSpeed);
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VelocityThreshold: " << this->VelocityThreshold << " m/s\n";
  os << indent << "Window: " << this->Window << "\n";
  os << indent << "WindowUnit: " << this->WindowUnit << "\n";
  os << indent << "InterpolationMethod: " << this->InterpolationMethod << "\n";
  os << indent << "CorrectTwitches: " << this->CorrectTwitches << "\n";
  os << indent << "CorrectJumps: " << this->CorrectJumps << "\n";
  os << indent << "LengthUnit: " << this->LengthUnit << "\n";
  os << indent << "TreatZerosAsMissing: " << this->TreatZerosAsMissing << "\n";
  os << indent << "NumberOfCorrections: " << this->NumberOfCorrections << "\n";
  os << indent << "Controller: " << this->Controller.GetPointer() << "\n";
}
