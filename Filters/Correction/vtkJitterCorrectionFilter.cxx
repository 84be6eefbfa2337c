// SPDX-License-Identifier: BSD-3-Clause
#include "vtkJitterCorrectionFilter.h"

#include "ExecutionProgress.h"
#include "HugePages.h"
#include "InPlaceCorrection.h"
#include "JitterError.h"
#include "JointChoices.h"
#include "Labels.h"
#include "Methods.h"
#include "ParameterChecks.h"
#include "ProcessGroup.h"
#include "ProcessingSteps.h"
#include "SmpThreads.h"
#include "SpeedSummary.h"
#include "Speeds.h"
#include "ThreadPace.h"
#include "TimeSteps.h"
#include "Units.h"
#include "vtkGatheredRecording.h"
#include "vtkJointArrays.h"
#include "vtkJointRecordingInBlocks.h"
#include "vtkJointRecordingKeys.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationStringVectorKey.h"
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
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkJitterCorrectionFilter);

// The property values are the core's, from its one table of methods and units (Methods.h,
// Units.h): the core alone validates them.
static_assert(
  vtkJitterCorrectionFilter::POSES == static_cast<int>(jitter::WindowUnit::Poses) &&
    vtkJitterCorrectionFilter::SECONDS == static_cast<int>(jitter::WindowUnit::Seconds) &&
    vtkJitterCorrectionFilter::MILLISECONDS == static_cast<int>(jitter::WindowUnit::Milliseconds) &&
    jitter::NumberOfWindowUnits == 3,
  "the window units differ from the core's");
static_assert(
  vtkJitterCorrectionFilter::DEFAULT == static_cast<int>(jitter::Method::Default) &&
    vtkJitterCorrectionFilter::LINEAR == static_cast<int>(jitter::Method::Linear) &&
    vtkJitterCorrectionFilter::CUBIC == static_cast<int>(jitter::Method::Cubic) &&
    vtkJitterCorrectionFilter::PCHIP == static_cast<int>(jitter::Method::Pchip) &&
    vtkJitterCorrectionFilter::AKIMA == static_cast<int>(jitter::Method::Akima) &&
    vtkJitterCorrectionFilter::NEAREST == static_cast<int>(jitter::Method::Nearest) &&
    vtkJitterCorrectionFilter::NEAREST_UP == static_cast<int>(jitter::Method::NearestUp) &&
    vtkJitterCorrectionFilter::PREVIOUS == static_cast<int>(jitter::Method::Previous) &&
    vtkJitterCorrectionFilter::NEXT == static_cast<int>(jitter::Method::Next) &&
    vtkJitterCorrectionFilter::ZERO == static_cast<int>(jitter::Method::Zero) &&
    vtkJitterCorrectionFilter::SLINEAR == static_cast<int>(jitter::Method::SLinear) &&
    vtkJitterCorrectionFilter::QUADRATIC == static_cast<int>(jitter::Method::Quadratic) &&
    jitter::NumberOfMethods == 12,
  "the interpolation methods differ from the core's");
static_assert(
  vtkJitterCorrectionFilter::MILLIMETERS == static_cast<int>(jitter::NumberOfLengthUnits),
  "the length units differ from the core's (0 is Auto, then the core's table)");

namespace
{

// Adds, when a range of poses is done, its poses and time to the threads' pace.
struct RangeTimer
{
  jitter::ThreadPace& Pace;
  std::size_t Poses;
  std::chrono::steady_clock::time_point Start;
  ~RangeTimer()
  {
    this->Pace.Add(this->Poses,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count());
  }
};

// `array`, named and sized for `rows` rows, as a new column of `table`. Or, when one of
// the `reusable` tables has a column of that name and type that nothing else holds (no
// consumer downstream kept it), that column: its memory, and a string column's strings, are
// written again rather than let go and made anew, which for a dirty recording's million
// strings is serial work.
template<typename Array>
vtkSmartPointer<Array> AddColumn(vtkTable* table, vtkSmartPointer<Array> array, const char* name,
  vtkIdType rows, std::initializer_list<vtkTable*> reusable = {})
{
  for (vtkTable* reused : reusable)
  {
    Array* kept = reused ? Array::SafeDownCast(reused->GetColumnByName(name)) : nullptr;
    if (kept && kept->GetReferenceCount() == 1 && kept->GetNumberOfComponents() == 1)
    {
      array = kept;
      break;
    }
  }
  array->SetName(name);
  array->SetNumberOfTuples(rows);
  if (vtkDataArray::SafeDownCast(array))
  {
    // Filled next, in parallel: a dirty hour's columns come in huge pages (HugePages.h).
    jitter::AdviseHugePages(
      array->GetVoidPointer(0), static_cast<std::size_t>(array->GetDataSize()) *
                                  static_cast<std::size_t>(array->GetDataTypeSize()));
  }
  table->AddColumn(array);
  return array;
}

// Whether `table` has none of `other`'s columns (and is there at all).
bool SharesNoColumn(vtkTable* table, vtkTable* other)
{
  if (!table)
  {
    return false;
  }
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    vtkAbstractArray* column = table->GetColumn(c);
    for (vtkIdType d = 0; other && d < other->GetNumberOfColumns(); ++d)
    {
      if (other->GetColumn(d) == column)
      {
        return false;
      }
    }
  }
  return true;
}

vtkSmartPointer<vtkIdTypeArray> CountArray(const char* name, std::size_t value)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->InsertNextValue(static_cast<vtkIdType>(value));
  return array;
}
// The arrays that record a correction with `parameters` in the metadata of `input`, as the
// reference toolbox records it: MetadataKeys (with processing_steps added when the input
// has none) and processing_steps with the correction's entry appended. Empty arrays and
// the reason when the input's processing_steps is not a list.
std::string RecordCorrection(vtkDataObject* input, const jitter::Parameters& parameters,
  std::vector<vtkSmartPointer<vtkStringArray>>& history)
{
  history.clear();
  auto metadata = vtkJointArrays::Metadata(input);
  auto steps = std::find_if(metadata.begin(), metadata.end(),
    [](const auto& entry) { return entry.first == jitter::ProcessingStepsKey; });
  if (steps == metadata.end())
  {
    steps = metadata.emplace(metadata.end(), jitter::ProcessingStepsKey, std::string());
  }
  try
  {
    steps->second = jitter::AppendProcessingStep(steps->second, jitter::CorrectionStep(parameters));
  }
  catch (const jitter::Error& error)
  {
    return error.what();
  }
  // The keys in order (MetadataArrays' first array), and the list that changed.
  history = { vtkJointArrays::MetadataArrays(metadata).front(),
    vtkJointArrays::TextArray(
      vtkJointArrays::MetadataArrayName(jitter::ProcessingStepsKey), steps->second) };
  return {};
}

// The properties as the core takes them, unchecked: the core alone validates them. The
// length unit is resolved against the input's separately.
jitter::Parameters ParametersOf(vtkJitterCorrectionFilter* filter)
{
  jitter::Parameters parameters;
  parameters.VelocityThreshold = filter->GetVelocityThreshold();
  parameters.Window = filter->GetWindow();
  parameters.Unit = static_cast<jitter::WindowUnit>(filter->GetWindowUnit());
  parameters.InterpolationMethod = static_cast<jitter::Method>(filter->GetInterpolationMethod());
  parameters.CorrectTwitches = filter->GetCorrectTwitches() != 0;
  parameters.CorrectJumps = filter->GetCorrectJumps() != 0;
  parameters.TreatZerosAsMissing = filter->GetTreatZerosAsMissing() != 0;
  return parameters;
}

// The blocks of joints of a correction, a thread each at most: with the positions kept by
// blocks, theirs (each split evenly when there are more threads than blocks), so that no
// two threads share a row and a block's events come whole; else as many as threads, the
// calling thread's as wide as its pace says.
std::vector<std::size_t> CorrectionBlocks(const jitter::PositionLayout& layout, std::size_t joints,
  std::size_t threads, const jitter::ThreadPace& pace)
{
  if (layout.IsPoseMajor())
  {
    const std::size_t blocks = std::min(threads, joints);
    return jitter::BlockBounds(joints, blocks, pace.CallerShare(blocks));
  }
  const std::size_t split =
    std::max<std::size_t>(1, (threads + layout.Blocks() - 1) / layout.Blocks());
  std::vector<std::size_t> bounds{ 0 };
  for (std::size_t b = 0; b < layout.Blocks(); ++b)
  {
    const std::size_t begin = layout.BlockBegin(b);
    const std::size_t width = layout.BlockEnd(b) - begin;
    const std::size_t pieces = std::max<std::size_t>(1, std::min(split, width));
    for (std::size_t k = 1; k <= pieces; ++k)
    {
      bounds.push_back(begin + width * k / pieces);
    }
  }
  return bounds;
}

// Calls `visit(rows, from, to)` for each part [from, to) of joints [begin, end) that lies in
// one block of `layout`, with that block's rows: code that reads pose-major rows reads a
// block's as they are.
template<typename Visit>
void ForRowsOf(const jitter::PositionLayout& layout, double* positions, vtkIdType begin,
  vtkIdType end, Visit&& visit)
{
  for (auto from = static_cast<std::size_t>(begin); from < static_cast<std::size_t>(end);)
  {
    const std::size_t block = layout.BlockOf(from);
    const std::size_t to = std::min(static_cast<std::size_t>(end), layout.BlockEnd(block));
    visit(layout.Rows(positions, block), from, to);
    from = to;
  }
}

} // namespace

struct vtkJitterCorrectionFilter::Internals
{
  explicit Internals(vtkAlgorithm* self)
    : Execution(self)
  {
  }
  jitter::ExecutionProgress Execution;
  jitter::Progress Taking; // while the input is taken in step by step

  // What upstream announced.
  bool Temporal = false;
  std::vector<double> Times;
  std::string TimesError;
  vtkExecutive* Upstream = nullptr;
  vtkMTimeType UpstreamMTime = 0;
  int Piece = 0; // the piece of the recording the input holds
  int Pieces = 1;

  // The whole input, corrected in place.
  vtkGatheredRecording Recording;

  // The correction of the whole recording.
  std::string ResultError;
  std::vector<std::uint8_t> Labels;
  std::vector<std::uint8_t> Missing;
  std::vector<std::uint8_t> Candidates; // the correction's own, rewritten by every execution
  double MetresPerUnit = 1.0;

  // What the output reports of the whole recording: when the input is distributed, the
  // figures of every process's joints, with their indices in the whole recording.
  bool Settled = false; // result or error known for the kept input and the properties
  vtkMTimeType SettledMTime = 0;
  std::vector<jitter::Event> Events;        // in pose order, then joint order
  std::vector<jitter::SpeedSummary> Speeds; // of the input, one per joint
  // The input's speeds depend on the input, its unit and what is missing, not on the
  // thresholds: kept between corrections, for that unit and rule.
  std::vector<jitter::JointSpeeds> SpeedCache;
  bool SpeedCacheValid = false;
  double SpeedCacheScale = 1.0;
  bool SpeedCacheZeros = false;
  std::vector<std::string> Names;       // of every joint of the recording
  jitter::JointChoices Choices;         // which joints, with which parameters
  std::vector<std::string> InputNames;  // as upstream announces them, if it does
  jitter::Parameters Used;              // the parameters of the last correction
  vtkSmartPointer<vtkTable> EventTable; // what output port 1 shows
  // The artifact table before it, while something downstream held its columns when the
  // last one was made: its columns for the next table, once let go (FillEvents).
  vtkSmartPointer<vtkTable> SpareEvents;
  vtkSmartPointer<vtkTable> SpeedTable; // what output port 2 shows
  // The corrected recording as attached to every output step when it is kept by blocks
  // of joints: one for each correction, made pose-major only if a consumer asks for it.
  vtkSmartPointer<vtkJointRecordingInBlocks> Attached;
  // The events of each block of joints of the last correction, before they are merged
  // into Events: their memory serves the next correction.
  std::vector<std::vector<jitter::Event>> BlockEvents;
  vtkIdType JointOffset = 0; // of this process's first joint in the recording
  jitter::Counts Totals;
  // A handed-over recording corrected without an undo log (nothing asks for the input
  // positions): another correction takes the input again from upstream.
  bool NoOriginals = false;
  // The input's metadata with this correction recorded (MetadataKeys and processing_steps),
  // put over the input's own arrays of those names in every output step.
  std::vector<vtkSmartPointer<vtkStringArray>> History;

  void ForgetInput()
  {
    this->Recording.Forget();
    this->Events.clear();
    this->Speeds.clear();
    this->SpeedCache.clear();
    this->SpeedCacheValid = false;
    this->Labels.clear();
    this->Missing.clear();
    this->Candidates.clear();
    this->SpareEvents = nullptr;
    this->Attached = nullptr;
    this->BlockEvents.clear();
    this->Settled = false;
    this->NoOriginals = false;
  }

  // The names of the joints this process holds, the first being joint `offset` of the
  // whole recording.
  std::vector<std::string> LocalNames(vtkIdType offset) const
  {
    std::vector<std::string> names = this->Recording.GetJointNames();
    names.resize(static_cast<std::size_t>(this->Recording.GetNumberOfJoints()));
    vtkJointArrays::NameUnnamedJoints(names, offset);
    return names;
  }
};

//------------------------------------------------------------------------------
vtkJitterCorrectionFilter::vtkJitterCorrectionFilter()
  : Controller(vtkMultiProcessController::GetGlobalController())
  , Internal(new Internals(this))
{
  this->SetNumberOfOutputPorts(3);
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
vtkMTimeType vtkJitterCorrectionFilter::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Internal->Execution.ModifiedTime());
}

//------------------------------------------------------------------------------
int vtkJitterCorrectionFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1 || port == 2)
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
  std::vector<double> times = vtkJointArrays::TimeSteps(inputVector[0]->GetInformationObject(0));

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
  // The joints, for the selection list, before any data flows, when upstream names them.
  internal.InputNames.clear();
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformationStringVectorKey* names = vtkJointRecordingKeys::JOINT_NAMES();
  for (int n = 0; inInfo && inInfo->Has(names) && n < inInfo->Length(names); ++n)
  {
    internal.InputNames.emplace_back(inInfo->Get(names, n));
  }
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
  if (internal.NoOriginals && (!internal.Settled || this->GetMTime() > internal.SettledMTime))
  {
    internal.ForgetInput(); // corrected in place, its originals kept nowhere: taken again
  }
  if (!internal.Temporal || !internal.TimesError.empty())
  {
    return 1; // the request goes upstream as it came
  }
  // Once the whole input is kept, upstream is asked for the step it already holds, so that
  // it does not execute again.
  inputVector[0]->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
    internal.Recording.TimeToRequest(internal.Times));
  return 1;
}

//------------------------------------------------------------------------------
int vtkJitterCorrectionFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const jitter::SmpThreadsScope threads; // SmpThreads.h
  Internals& internal = *this->Internal;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  for (int port : { 1, 2 })
  {
    if (vtkTable* table = vtkTable::GetData(outputVector, port))
    {
      table->Initialize(); // filled again below unless the input is refused
    }
  }

  jitter::ExecutionProgress& execution = internal.Execution;
  // An update asks for each output port in turn (ParaView's always does): a stop stands for
  // the tables of the same update, and the next request for the recording runs again.
  if (execution.WasStopped() && request->Get(vtkExecutive::FROM_OUTPUT_PORT()) > 0)
  {
    output->Initialize();
    return 1;
  }
  execution.ClearStopped();
  const auto stages = execution.Stages();
  // Refused until corrected: a consumer of an empty output says nothing more about it.
  auto refuse = [outputVector](bool refused)
  {
    for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    {
      vtkJointRecordingKeys::SetRefused(outputVector->GetInformationObject(port), refused);
    }
  };
  refuse(true);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!internal.Temporal)
  {
    // An empty input is what a source that failed (and said why) or was stopped gives: no
    // second message about it.
    if (!input || input->GetNumberOfPoints() == 0)
    {
      output->Initialize();
      return 1;
    }
    // Nothing to correct, but parameters that could never correct anything are still wrong.
    const std::string invalid = jitter::ValidateParameters(ParametersOf(this));
    if (!invalid.empty())
    {
      vtkErrorMacro(<< invalid);
      output->Initialize();
      return 1;
    }
    vtkWarningMacro("The input has a single time step: there is no motion to correct, so it "
                    "passes through unchanged. Give a recording of two poses or more.");
    output->ShallowCopy(input);
    refuse(false);
    return 1;
  }
  if (!internal.TimesError.empty())
  {
    vtkErrorMacro("Invalid input time steps: " << internal.TimesError);
    output->Initialize();
    return 1;
  }

  // Gather: one time step per execution, or all of them with the first. Collective steps
  // below are taken by every process at the same point; gathering involves none, so a
  // process that stops early on bad input simply waits for the others.
  vtkMultiProcessController* group =
    jitter::parallel::DistributedGroup(this->Controller, internal.Piece, internal.Pieces);
  vtkGatheredRecording& recording = internal.Recording;
  if (!group && vtkJointRecordingKeys::RefusedUpstream(inInfo))
  {
    internal.ForgetInput(); // upstream said why; it is pulled again once it gives data
    output->Initialize();
    return 1;
  }
  bool stopped = false;
  if (recording.IsGathering())
  {
    const bool more =
      recording.Take(inputVector[0]->GetInformationObject(0), internal.Times, group != nullptr);
    if (more)
    {
      if (recording.StepsTaken() == 1)
      {
        internal.Taking = execution.Stage("Taking the recording in", 0.0, 0.25);
      }
      try
      {
        // Step by step, taking the input in is most of the work: a quarter of the progress.
        internal.Taking.Report(
          static_cast<double>(recording.StepsTaken()), static_cast<double>(internal.Times.size()));
        request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
        return 1;
      }
      catch (const jitter::Stopped&)
      {
        stopped = true; // what was taken is dropped below
      }
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    internal.Settled = false;
  }

  // Correct and share, once per input and set of properties.
  if (stopped || !internal.Settled || this->GetMTime() > internal.SettledMTime)
  {
    internal.ResultError.clear();
    if (!stopped && recording.Error().empty())
    {
      stopped = !this->Correct();
    }
    this->Share(group, stopped);
    if (stopped)
    {
      // Nothing is shown of a recording taken in part, or corrected in part (Correct() has
      // put the input back): the next update starts again.
      if (recording.IsGathering() || !recording.IsComplete())
      {
        internal.ForgetInput();
      }
      internal.Settled = false;
      execution.MarkStopped();
      output->Initialize();
      return 1;
    }
    internal.Settled = true;
    internal.SettledMTime = this->GetMTime();
    // The tables do not change with time: made once, then handed out by reference.
    const vtkSmartPointer<vtkTable> lastEvents = internal.EventTable;
    const vtkSmartPointer<vtkTable> spareEvents = std::move(internal.SpareEvents);
    internal.EventTable = vtkSmartPointer<vtkTable>::New();
    internal.SpeedTable = vtkSmartPointer<vtkTable>::New();
    if (recording.Error().empty() && internal.ResultError.empty())
    {
      this->FillEvents(internal.EventTable, lastEvents, spareEvents);
      this->FillSpeeds(internal.SpeedTable);
      // ParaView's pipeline holds the last table's columns (the output port's post filter)
      // until it executes again, after this correction: kept, they are free to be written
      // again by the next one.
      if (SharesNoColumn(lastEvents, internal.EventTable))
      {
        internal.SpareEvents = lastEvents;
      }
    }
  }
  if (!recording.Error().empty())
  {
    vtkErrorMacro("Invalid input: " << recording.Error());
    output->Initialize();
    return 1;
  }
  if (!internal.ResultError.empty())
  {
    vtkErrorMacro(<< internal.ResultError);
    output->Initialize();
    return 1;
  }

  // Fill the output: the time step asked for.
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
  if (vtkTable* speeds = vtkTable::GetData(outputVector, 2))
  {
    speeds->ShallowCopy(internal.SpeedTable);
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), requested);
  refuse(false);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkJitterCorrectionFilter::Correct()
{
  Internals& internal = *this->Internal;
  vtkGatheredRecording& recording = internal.Recording;
  internal.Attached = nullptr; // the positions change: a new record of them is attached

  jitter::Parameters parameters = ParametersOf(this);
  internal.ResultError = jitter::ResolveLengthUnit(
    this->LengthUnit, recording.GetLengthUnit(), parameters.MetresPerUnit);
  if (internal.ResultError.empty())
  {
    internal.ResultError = jitter::ValidateParameters(parameters);
  }
  if (!internal.ResultError.empty())
  {
    return true;
  }

  // A previous correction is undone first: with the originals upstream, a range of poses
  // at a time as they are prepared (below), the rows read once while in cache.
  const bool restoreWhilePreparing = recording.RestoresByPoses(internal.Labels);
  if (!restoreWhilePreparing)
  {
    recording.Restore(internal.Labels);
  }
  const std::size_t poses = internal.Times.size();
  const vtkIdType joints = recording.GetNumberOfJoints();
  const auto samples = poses * static_cast<std::size_t>(joints);
  double* positions = recording.GetPositions();
  // A recording handed over by its producer is this filter's alone: unless the input
  // positions are shown (KeepInputPositions), its originals are not kept (for the hour, a
  // log of a third of its size), and a property change takes it again from upstream.
  const bool logUndo =
    recording.UndoLogToFill() != nullptr && (!recording.IsHandedOver() || this->KeepInputPositions);
  internal.NoOriginals = internal.NoOriginals || (recording.UndoLogToFill() && !logUndo);
  vtkSMPThreadLocal<jitter::UndoLog> undo;
  try
  {
    // Joints are matched by name; names this process does not hold are checked once
    // every process's names are known (Share).
    const std::vector<jitter::JointSetting> settings =
      internal.Choices.SettingsFor(internal.LocalNames(0), parameters);
    internal.Used = parameters;
    jitter::InPlaceCorrection correction(
      internal.Times.data(), poses, static_cast<std::size_t>(joints), parameters, settings);
    const jitter::PositionLayout& layout = recording.GetLayout();
    if (!layout.IsPoseMajor())
    {
      correction.SetLayout(layout);
    }
    const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    // The samples are first prepared by contiguous ranges of poses on the threads (Prepare:
    // missing flags, labels cleared, the steps that may be too fast marked), then each block
    // of joints visits only the marked ones. Read by blocks of joints, every position would
    // be read in a part of every pose: far slower on two threads than a contiguous part each
    // (2 threads each reading half of every 1,536-byte row of 160 MB: 17.4 ms; each
    // reading one half: 5.9 ms).
    // A byte a sample each: in huge pages when new (HugePages.h), their pages made present
    // on the threads; Prepare writes every byte of them.
    for (std::vector<std::uint8_t>* bytes :
      { &internal.Labels, &internal.Missing, &internal.Candidates })
    {
      if (bytes->size() == samples)
      {
        continue;
      }
      if (bytes->capacity() < samples)
      {
        std::vector<std::uint8_t>().swap(*bytes);
        bytes->reserve(samples);
        jitter::AdviseHugePages(bytes->data(), samples);
      }
      bytes->clear();
      jitter::PopulatePagesInPieces(bytes->data(), samples, &jitter::RunOnSmpThreads);
      bytes->resize(samples);
    }
    // The ranges of poses go to the threads as they come: how much each did, and how fast,
    // sizes the blocks of joints below (ThreadPace.h).
    const std::thread::id caller = std::this_thread::get_id();
    jitter::ThreadPace pace(caller);
    {
      auto prepare = [&](std::size_t first, std::size_t last)
      {
        correction.Prepare(positions, internal.Labels.data(), internal.Missing.data(),
          internal.Candidates.data(), first, last);
      };
      const auto ranges = static_cast<std::size_t>(threads) * 4;
      auto rangeStart = [&](std::size_t r) { return poses * r / ranges; };
      jitter::RunOnSmpThreads(ranges,
        [&](std::size_t r)
        {
          const std::size_t first = rangeStart(r);
          const std::size_t last = rangeStart(r + 1);
          const RangeTimer timer{ pace, last - first, std::chrono::steady_clock::now() };
          if (!restoreWhilePreparing)
          {
            prepare(first, last);
            return;
          }
          // Put back, then prepared, in slices that stay in cache. A range's first pose
          // is prepared once every range is put back: its test reads the pose before.
          constexpr std::size_t Slice = 256;
          for (std::size_t from = first; from < last; from += Slice)
          {
            const std::size_t to = std::min(last, from + Slice);
            recording.RestorePoses(internal.Labels, from, to);
            prepare(from == first && first > 0 ? from + 1 : from, to);
          }
        });
      for (std::size_t r = 1; restoreWhilePreparing && r < ranges; ++r)
      {
        if (rangeStart(r) < rangeStart(r + 1))
        {
          prepare(rangeStart(r), rangeStart(r) + 1);
        }
      }
    }
    internal.MetresPerUnit = parameters.MetresPerUnit;
    const bool summarize = this->SummarizeSpeeds != 0;
    internal.Speeds.assign(
      summarize ? static_cast<std::size_t>(joints) : 0, jitter::SpeedSummary{});
    const bool speedsKept = internal.SpeedCacheValid &&
                            internal.SpeedCacheScale == parameters.MetresPerUnit &&
                            internal.SpeedCacheZeros == parameters.TreatZerosAsMissing &&
                            internal.SpeedCache.size() == static_cast<std::size_t>(joints);
    if (!speedsKept && summarize)
    {
      internal.SpeedCacheValid = false;
      internal.SpeedCache.assign(static_cast<std::size_t>(joints), jitter::JointSpeeds{});
    }
    // Joints are independent: blocks of them are corrected on as many threads as the SMP
    // backend offers; the result is the same whatever the number of threads.
    vtkSMPThreadLocal<jitter::Counts> counts;
    // One block of joints a thread, as wide as can be: near artifacts, a block reads its
    // part of the poses ahead (InPlaceCorrection.cxx), and a narrower block reads the same
    // memory again for its part of it. With the positions kept by blocks of joints, those
    // blocks (CorrectionBlocks); else, with threads, the calling thread's block is as wide
    // as its pace in Prepare says (the others share the rest), so that a slower core does
    // not keep the others waiting.
    // VTK's progress events are the calling thread's to send. With the sequential backend
    // (VTK's default) it runs every block, reports by poses, and a stop leaves the block by
    // an exception. With threads, the calling thread corrects blocks beside the others (no
    // thread is started for it: one started for each correction cost 0.4 ms, and its blocks
    // often waited milliseconds for a core); every block keeps its own fraction, the calling
    // thread reports their sum from inside its blocks, and a stop asked there is seen by
    // every block at its next report: each returns part corrected, and all is put back.
    const jitter::Progress progress =
      internal.Execution.Stage("Correcting jitter", recording.StepsTaken() > 1 ? 0.25 : 0.0, 1.0);
    progress.Report(0.0, 1.0);
    const bool sequential = std::string(vtkSMPTools::GetBackend()) == "Sequential";
    const std::vector<std::size_t> bounds = CorrectionBlocks(
      layout, static_cast<std::size_t>(joints), static_cast<std::size_t>(threads), pace);
    const std::size_t blockCount = bounds.size() - 1;
    const std::unique_ptr<std::atomic<double>[]> shares(
      new std::atomic<double>[sequential ? 0 : blockCount]);
    for (std::size_t b = 0; !sequential && b < blockCount; ++b)
    {
      shares[b].store(0.0, std::memory_order_relaxed);
    }
    const std::size_t eventsBefore = internal.Events.size();
    std::atomic<bool> stopping{ false };
    auto overall = [&]
    {
      double done = 0.0;
      for (std::size_t b = 0; b < blockCount; ++b)
      {
        done += shares[b].load(std::memory_order_relaxed) *
                static_cast<double>(bounds[b + 1] - bounds[b]);
      }
      return done / static_cast<double>(joints);
    };
    // Each block's events in a list of its own, kept from one correction to the next: the
    // same blocks list about as many events again, into memory already there.
    internal.BlockEvents.resize(blockCount);
    for (std::vector<jitter::Event>& found : internal.BlockEvents)
    {
      found.clear();
    }
    // `share`: where the block keeps its fraction done (threads only).
    auto correctBlock = [&](std::size_t block, std::atomic<double>* share)
    {
      const auto begin = static_cast<vtkIdType>(bounds[block]);
      const auto end = static_cast<vtkIdType>(bounds[block + 1]);
      if (stopping.load())
      {
        return; // a block not begun when the stop came
      }
      // Told the fraction of the recording's joints done, the block keeps its own part.
      const jitter::Progress own(
        [&, share, begin, end](double fraction)
        {
          share->store((fraction * static_cast<double>(joints) - static_cast<double>(begin)) /
                         static_cast<double>(end - begin),
            std::memory_order_relaxed);
          if (stopping.load())
          {
            return false; // stopped: nothing more is reported
          }
          if (std::this_thread::get_id() == caller)
          {
            try
            {
              progress.Report(overall(), 1.0);
            }
            catch (const jitter::Stopped&)
            {
              stopping.store(true);
              throw;
            }
          }
          return true;
        });
      // The speeds of the input, while the block is as it came.
      if (!speedsKept && summarize)
      {
        ForRowsOf(layout, positions, begin, end,
          [&](const jitter::PositionRows& rows, std::size_t from, std::size_t to)
          {
            jitter::SummarizeSpeeds(internal.Times.data(), poses, rows.Stride, rows.Data, from, to,
              parameters.MetresPerUnit, parameters.TreatZerosAsMissing,
              internal.SpeedCache.data() + from);
          });
      }
      // Each joint's steps above its threshold: from the fastest speeds kept, or, for a
      // threshold below them, counted through the block in one pass.
      std::vector<double> throughBlock(
        static_cast<std::size_t>(end - begin), std::numeric_limits<double>::quiet_NaN());
      bool anyThrough = false;
      for (vtkIdType j = begin; summarize && j < end; ++j)
      {
        const auto joint = static_cast<std::size_t>(j);
        const double threshold =
          joint < settings.size() && !std::isnan(settings[joint].VelocityThreshold)
            ? settings[joint].VelocityThreshold
            : parameters.VelocityThreshold;
        const jitter::JointSpeeds& kept = internal.SpeedCache[joint];
        jitter::SpeedSummary& summary = internal.Speeds[joint];
        summary = kept.Summary;
        if (kept.CountsAbove(threshold))
        {
          summary.StepsAboveThreshold = kept.StepsAbove(threshold);
        }
        else
        {
          throughBlock[static_cast<std::size_t>(j - begin)] = threshold;
          anyThrough = true;
        }
      }
      if (anyThrough)
      {
        std::vector<std::size_t> above(throughBlock.size());
        ForRowsOf(layout, positions, begin, end,
          [&](const jitter::PositionRows& rows, std::size_t from, std::size_t to)
          {
            const std::size_t k = from - static_cast<std::size_t>(begin);
            jitter::CountStepsAbove(internal.Times.data(), poses, rows.Stride, rows.Data, from, to,
              parameters.MetresPerUnit, parameters.TreatZerosAsMissing, throughBlock.data() + k,
              above.data() + k);
          });
        for (std::size_t k = 0; k < above.size(); ++k)
        {
          if (!std::isnan(throughBlock[k]))
          {
            internal.Speeds[static_cast<std::size_t>(begin) + k].StepsAboveThreshold = above[k];
          }
        }
      }
      // Filled through a vector of this thread's own, not the one in BlockEvents: beside
      // the other blocks' there, its end would share a cache line with theirs, written at
      // every event by the other threads.
      std::vector<jitter::Event> found;
      found.swap(internal.BlockEvents[block]);
      // Room for as many events as the last correction had in as many joints (a property
      // change rarely moves that far): a dirty hour's millions are not copied as they grow.
      if (this->ListArtifacts && eventsBefore > 0)
      {
        found.reserve(std::min(poses * static_cast<std::size_t>(end - begin),
          eventsBefore / static_cast<std::size_t>(joints) * static_cast<std::size_t>(end - begin) *
              9 / 8 +
            16));
      }
      try
      {
        counts.Local() += correction.Run(positions, internal.Labels.data(), internal.Missing.data(),
          static_cast<std::size_t>(begin), static_cast<std::size_t>(end),
          logUndo ? &undo.Local() : nullptr, this->ListArtifacts ? &found : nullptr,
          sequential ? &progress : &own, internal.Candidates.data());
      }
      catch (const jitter::Stopped&)
      {
        if (sequential)
        {
          throw; // the block runs on the calling thread, which stops now
        }
        // Left part corrected, what it changed in its undo log and the labels: every
        // backend's threads return, and the caller stops below.
        stopping.store(true);
      }
      internal.BlockEvents[block].swap(found);
    };
    if (sequential)
    {
      for (std::size_t b = 0; b < blockCount; ++b)
      {
        correctBlock(b, nullptr);
      }
    }
    else
    {
      // As many pieces as blocks, each taking a block: the calling thread the first, sized
      // for it; if the other threads took every piece of the round, it corrects the first
      // after it.
      jitter::BlockHandout handout(blockCount, caller);
      auto correctBlockNumber = [&](std::size_t b) { correctBlock(b, &shares[b]); };
      jitter::RunOnSmpThreads(blockCount,
        [&](std::size_t)
        {
          const std::size_t b = handout.Take();
          if (b < blockCount)
          {
            correctBlockNumber(b);
          }
        });
      if (handout.TakeFirstIfLeft())
      {
        correctBlockNumber(0);
      }
      if (stopping.load())
      {
        throw jitter::Stopped();
      }
    }
    progress.Report(1.0, 1.0);
    internal.Totals = jitter::Counts{};
    for (const jitter::Counts& c : counts)
    {
      internal.Totals += c;
    }
    for (jitter::UndoLog& entries : undo)
    {
      recording.KeepUndo(entries);
    }
    const jitter::PieceRunner onThreads = &jitter::RunOnSmpThreads;
    jitter::MergeEventRuns(internal.BlockEvents, internal.Events, &onThreads);
    // Kept from before, or measured now; else not there.
    internal.SpeedCacheValid = speedsKept || summarize;
    internal.SpeedCacheScale = parameters.MetresPerUnit;
    internal.SpeedCacheZeros = parameters.TreatZerosAsMissing;
    const std::string unrecorded =
      RecordCorrection(internal.Recording.GetStructure(), parameters, internal.History);
    if (!unrecorded.empty())
    {
      // The correction stands; only its record cannot join what the input holds.
      vtkWarningMacro(<< "The input's metadata: " << unrecorded
                      << "; it is kept as it is, without a record of this correction.");
    }
    ++this->NumberOfCorrections;
  }
  catch (const jitter::Error& error)
  {
    if (restoreWhilePreparing)
    {
      recording.Restore(internal.Labels); // unless Prepare has been there already
    }
    internal.ResultError = error.what();
  }
  catch (const jitter::Stopped&)
  {
    // Whatever was changed is put back: the kept input stays whole, for the next run.
    for (jitter::UndoLog& entries : undo)
    {
      entries.Restore(positions, recording.GetLayout());
    }
    recording.Restore(internal.Labels);
    internal.Labels.clear();
    internal.Events.clear();
    internal.SpeedCacheValid = false;
    return false;
  }
  catch (const std::bad_alloc&)
  {
    // Whatever was changed before memory ran out is put back: the kept input stays whole.
    for (jitter::UndoLog& entries : undo)
    {
      entries.Restore(positions, recording.GetLayout());
    }
    recording.Restore(internal.Labels);
    internal.ResultError = "not enough memory to correct the recording";
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::CheckJointNames()
{
  Internals& internal = *this->Internal;
  const std::vector<std::string> unknown = internal.Choices.UnknownNames(internal.Names);
  if (!unknown.empty())
  {
    internal.ResultError = "Joint selection or parameters: " +
                           jitter::JointChoices::UnknownNamesMessage(unknown, internal.Names);
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::SetJointStatus(const char* name, int status)
{
  if (name && this->Internal->Choices.SetCorrected(name, status != 0))
  {
    this->Modified();
  }
}

int vtkJitterCorrectionFilter::GetJointStatus(const char* name)
{
  return name && this->Internal->Choices.IsCorrected(name) ? 1 : 0;
}

void vtkJitterCorrectionFilter::EnableAllJoints()
{
  this->Internal->Choices.CorrectEveryJoint();
  this->Modified();
}

int vtkJitterCorrectionFilter::GetNumberOfJoints()
{
  const Internals& internal = *this->Internal;
  return static_cast<int>(
    internal.InputNames.empty() ? internal.Names.size() : internal.InputNames.size());
}

const char* vtkJitterCorrectionFilter::GetJointName(int index)
{
  const Internals& internal = *this->Internal;
  const std::vector<std::string>& names =
    internal.InputNames.empty() ? internal.Names : internal.InputNames;
  return index >= 0 && static_cast<std::size_t>(index) < names.size() ? names[index].c_str()
                                                                      : nullptr;
}

void vtkJitterCorrectionFilter::AddJointParameters(
  const char* name, const char* threshold, const char* window)
{
  this->Internal->Choices.AddParameters(
    { name ? name : "", threshold ? threshold : "", window ? window : "" });
  this->Modified();
}

void vtkJitterCorrectionFilter::ClearJointParameters()
{
  if (!this->Internal->Choices.Parameters().empty())
  {
    this->Internal->Choices.ClearParameters();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::Share(vtkMultiProcessController* group, bool stopped)
{
  Internals& internal = *this->Internal;
  const bool failed =
    stopped || !internal.Recording.Error().empty() || !internal.ResultError.empty();
  if (!group)
  {
    if (!failed)
    {
      internal.Names = internal.LocalNames(0);
      internal.JointOffset = 0;
      this->CheckJointNames();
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
        " could not correct its joints (see its error, or it was stopped), so the recording is "
        "left uncorrected";
    }
    return;
  }

  const std::vector<vtkIdType> joints =
    jitter::parallel::AllGather(group, internal.Recording.GetNumberOfJoints());
  const vtkIdType offset = jitter::parallel::Offset(group, joints);
  internal.JointOffset = offset;
  internal.Names = jitter::parallel::AllGather(group, internal.LocalNames(offset));
  this->CheckJointNames(); // the same names, the same outcome, on every process

  vtkIdType totals[3] = { static_cast<vtkIdType>(internal.Totals.Twitches),
    static_cast<vtkIdType>(internal.Totals.Jumps),
    static_cast<vtkIdType>(internal.Totals.CorrectedPoints) };
  jitter::parallel::AllSum(group, totals, 3);
  internal.Totals.Twitches = static_cast<std::size_t>(totals[0]);
  internal.Totals.Jumps = static_cast<std::size_t>(totals[1]);
  internal.Totals.CorrectedPoints = static_cast<std::size_t>(totals[2]);

  // The processes' events, in rank order, are the runs of disjoint blocks of joints in
  // joint order: merged as the threads' runs are.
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
  const std::vector<vtkIdType> counts =
    jitter::parallel::AllGather(group, static_cast<vtkIdType>(internal.Events.size()));
  integers = jitter::parallel::AllGather(group, integers);
  peaks = jitter::parallel::AllGather(group, peaks);
  std::vector<std::vector<jitter::Event>> runs(counts.size());
  std::size_t i = 0;
  for (std::size_t r = 0; r < counts.size(); ++r)
  {
    for (vtkIdType k = 0; k < counts[r]; ++k, ++i)
    {
      jitter::Event e;
      e.Joint = static_cast<std::size_t>(integers[i * fields]);
      e.Type = static_cast<jitter::Label>(integers[i * fields + 1]);
      e.FirstPose = static_cast<std::size_t>(integers[i * fields + 2]);
      e.LastPose = static_cast<std::size_t>(integers[i * fields + 3]);
      e.PeakSpeed = peaks[i];
      runs[r].push_back(e);
    }
  }
  internal.Events = jitter::MergeEventRuns(runs);

  // The speed summaries, in joint order: rank order is joint order.
  std::vector<vtkIdType> steps;
  std::vector<double> speeds;
  for (const jitter::SpeedSummary& s : internal.Speeds)
  {
    steps.insert(steps.end(),
      { static_cast<vtkIdType>(s.MeasuredSteps), static_cast<vtkIdType>(s.StepsAboveThreshold) });
    speeds.insert(speeds.end(),
      { s.Percentile50, s.Percentile90, s.Percentile99, s.Percentile99_9, s.Maximum });
  }
  steps = jitter::parallel::AllGather(group, steps);
  speeds = jitter::parallel::AllGather(group, speeds);
  internal.Speeds.assign(steps.size() / 2, jitter::SpeedSummary{});
  for (std::size_t j = 0; j < internal.Speeds.size(); ++j)
  {
    jitter::SpeedSummary& s = internal.Speeds[j];
    s.MeasuredSteps = static_cast<std::size_t>(steps[2 * j]);
    s.StepsAboveThreshold = static_cast<std::size_t>(steps[2 * j + 1]);
    const double* v = speeds.data() + 5 * j;
    s.Percentile50 = v[0];
    s.Percentile90 = v[1];
    s.Percentile99 = v[2];
    s.Percentile99_9 = v[3];
    s.Maximum = v[4];
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::FillOutput(std::size_t step, vtkPolyData* output)
{
  Internals& internal = *this->Internal;
  const vtkGatheredRecording& recording = internal.Recording;
  const vtkIdType joints = recording.GetNumberOfJoints();
  const std::size_t first = step * static_cast<std::size_t>(joints);

  output->Initialize();
  output->CopyStructure(recording.GetStructure());
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(joints);
  recording.GetLayout().CopyPose(recording.GetPositions(), step, coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  output->SetPoints(points);

  vtkPointData* pd = output->GetPointData();
  recording.AddPointArrays(step, pd);
  auto labels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  labels->SetName(vtkJointArrays::ArtifactType);
  labels->SetNumberOfTuples(joints);
  std::copy_n(internal.Labels.data() + first, joints, labels->GetPointer(0));
  pd->AddArray(labels);
  // Active scalars: ParaView colours the corrected skeleton by what was done to each joint.
  pd->SetActiveScalars(vtkJointArrays::ArtifactType);
  auto speeds = vtkSmartPointer<vtkDoubleArray>::New();
  speeds->SetName(vtkJointArrays::Speed);
  speeds->SetNumberOfTuples(joints);
  // Speeds are derived per step on request: keeping them for every sample would cost as
  // much memory as the coordinates.
  jitter::ComputeSpeeds(internal.Times.data(), recording.GetLayout(), recording.GetPositions(),
    internal.Missing.data(), internal.MetresPerUnit, step, speeds->GetPointer(0));
  pd->AddArray(speeds);
  auto missing = vtkSmartPointer<vtkUnsignedCharArray>::New();
  missing->SetName(vtkJointArrays::Missing);
  missing->SetNumberOfTuples(joints);
  std::copy_n(internal.Missing.data() + first, joints, missing->GetPointer(0));
  pd->AddArray(missing);
  if (this->KeepInputPositions)
  {
    auto before = vtkSmartPointer<vtkDoubleArray>::New();
    before->SetName(vtkJointArrays::InputPosition);
    before->SetNumberOfComponents(3);
    before->SetNumberOfTuples(joints);
    recording.CopyInputStep(step, internal.Labels, before->GetPointer(0));
    pd->AddArray(before);
  }

  output->GetCellData()->ShallowCopy(recording.GetStructure()->GetCellData());
  vtkFieldData* fd = output->GetFieldData();
  fd->ShallowCopy(recording.GetStructure()->GetFieldData());
  const jitter::Counts& totals = internal.Totals;
  fd->AddArray(CountArray(vtkJointArrays::NumberOfTwitches, totals.Twitches));
  fd->AddArray(CountArray(vtkJointArrays::NumberOfJumps, totals.Jumps));
  fd->AddArray(CountArray(vtkJointArrays::NumberOfCorrectedPoints, totals.CorrectedPoints));
  if (!internal.Choices.Empty())
  {
    // With a selection or parameters of their own: which joints were corrected.
    auto corrected = vtkSmartPointer<vtkStringArray>::New();
    corrected->SetName("CorrectedJoints");
    for (const std::string& name : internal.Names)
    {
      if (internal.Choices.IsCorrected(name))
      {
        corrected->InsertNextValue(name);
      }
    }
    fd->AddArray(corrected);
  }
  for (vtkStringArray* array : internal.History)
  {
    fd->AddArray(array); // in place of the input's array of that name, if any
  }
  // Every corrected step, for a consumer that needs them all (the writer).
  vtkDoubleArray* all = recording.GetPositionArray();
  const auto firstJoint = static_cast<int>(internal.JointOffset);
  const auto endJoint = static_cast<int>(internal.JointOffset + joints);
  const auto totalJoints = static_cast<int>(internal.Names.size());
  if (all && recording.GetLayout().IsPoseMajor())
  {
    vtkJointRecordingKeys::Attach(output, all, firstJoint, endJoint, totalJoints);
  }
  else if (all)
  {
    if (!internal.Attached)
    {
      internal.Attached = vtkSmartPointer<vtkJointRecordingInBlocks>::New();
      internal.Attached->SetRecording(
        all, recording.GetLayout().Poses(), recording.GetLayout().BlockBounds());
    }
    vtkJointRecordingKeys::Attach(output, internal.Attached, firstJoint, endJoint, totalJoints);
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::FillEvents(vtkTable* table, vtkTable* last, vtkTable* spare)
{
  Internals& internal = *this->Internal;
  if (!table)
  {
    return;
  }
  table->Initialize();
  const auto rows = static_cast<vtkIdType>(internal.Events.size());
  auto column = [&](auto array, const char* name) {
    return AddColumn(table, array, name, rows, { last, spare });
  };
  auto joint = column(vtkSmartPointer<vtkIdTypeArray>::New(), "Joint");
  auto jointName = column(vtkSmartPointer<vtkStringArray>::New(), vtkJointArrays::JointName);
  auto type = column(vtkSmartPointer<vtkStringArray>::New(), "Type");
  auto firstPose = column(vtkSmartPointer<vtkIdTypeArray>::New(), "FirstPose");
  auto lastPose = column(vtkSmartPointer<vtkIdTypeArray>::New(), "LastPose");
  auto startTime = column(vtkSmartPointer<vtkDoubleArray>::New(), "StartTime");
  auto endTime = column(vtkSmartPointer<vtkDoubleArray>::New(), "EndTime");
  auto peakSpeed = column(vtkSmartPointer<vtkDoubleArray>::New(), "PeakSpeed");
  // What the row's joint was corrected with: the filter's own values, or the joint's.
  auto threshold = column(vtkSmartPointer<vtkDoubleArray>::New(), "VelocityThreshold");
  auto window = column(vtkSmartPointer<vtkDoubleArray>::New(), "Window");
  // Each joint's values, resolved once (a dirty recording has many rows per joint).
  std::vector<double> thresholds(internal.Names.size());
  std::vector<double> windows(internal.Names.size());
  for (std::size_t j = 0; j < internal.Names.size(); ++j)
  {
    internal.Choices.ValuesFor(internal.Names[j], internal.Used, thresholds[j], windows[j]);
  }
  // A dirty hour has millions of rows: filled in blocks on the SMP threads, each row's
  // values written in place (distinct rows, no array grows).
  vtkIdType* joints = joint->GetPointer(0);
  vtkStdString* names = jointName->GetPointer(0);
  vtkStdString* types = type->GetPointer(0);
  vtkIdType* firsts = firstPose->GetPointer(0);
  vtkIdType* lasts = lastPose->GetPointer(0);
  double* starts = startTime->GetPointer(0);
  double* ends = endTime->GetPointer(0);
  double* peaks = peakSpeed->GetPointer(0);
  double* thresholdValues = threshold->GetPointer(0);
  double* windowValues = window->GetPointer(0);
  constexpr vtkIdType RowsAPiece = 1 << 14;
  jitter::RunOnSmpThreads(static_cast<std::size_t>((rows + RowsAPiece - 1) / RowsAPiece),
    [&](std::size_t piece)
    {
      const vtkIdType begin = static_cast<vtkIdType>(piece) * RowsAPiece;
      const vtkIdType end = std::min(rows, begin + RowsAPiece);
      for (vtkIdType r = begin; r < end; ++r)
      {
        const jitter::Event& e = internal.Events[static_cast<std::size_t>(r)];
        const bool known = e.Joint < internal.Names.size();
        joints[r] = static_cast<vtkIdType>(e.Joint);
        if (known)
        {
          names[r] = internal.Names[e.Joint];
        }
        types[r] = jitter::LabelName(e.Type);
        firsts[r] = static_cast<vtkIdType>(e.FirstPose);
        lasts[r] = static_cast<vtkIdType>(e.LastPose);
        starts[r] = internal.Times[e.FirstPose];
        ends[r] = internal.Times[e.LastPose];
        peaks[r] = e.PeakSpeed;
        thresholdValues[r] = known ? thresholds[e.Joint] : internal.Used.VelocityThreshold;
        windowValues[r] = known ? windows[e.Joint] : internal.Used.Window;
      }
    });
  // Written through their pointers, perhaps over a last table's values: what any cache of
  // theirs (a lookup, a range) holds is out of date.
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    table->GetColumn(c)->DataChanged();
    table->GetColumn(c)->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkJitterCorrectionFilter::FillSpeeds(vtkTable* table)
{
  const Internals& internal = *this->Internal;
  table->Initialize();
  const auto rows = static_cast<vtkIdType>(internal.Speeds.size());
  auto column = [&](auto array, const char* name) { return AddColumn(table, array, name, rows); };
  auto joint = column(vtkSmartPointer<vtkIdTypeArray>::New(), "Joint");
  auto jointName = column(vtkSmartPointer<vtkStringArray>::New(), vtkJointArrays::JointName);
  auto corrected = column(vtkSmartPointer<vtkUnsignedCharArray>::New(), "Corrected");
  auto measured = column(vtkSmartPointer<vtkIdTypeArray>::New(), "MeasuredSteps");
  auto p50 = column(vtkSmartPointer<vtkDoubleArray>::New(), "Percentile50");
  auto p90 = column(vtkSmartPointer<vtkDoubleArray>::New(), "Percentile90");
  auto p99 = column(vtkSmartPointer<vtkDoubleArray>::New(), "Percentile99");
  auto p999 = column(vtkSmartPointer<vtkDoubleArray>::New(), "Percentile99_9");
  auto maximum = column(vtkSmartPointer<vtkDoubleArray>::New(), "Maximum");
  auto threshold = column(vtkSmartPointer<vtkDoubleArray>::New(), "VelocityThreshold");
  auto above = column(vtkSmartPointer<vtkIdTypeArray>::New(), "StepsAboveThreshold");
  for (vtkIdType r = 0; r < rows; ++r)
  {
    const auto j = static_cast<std::size_t>(r);
    const jitter::SpeedSummary& s = internal.Speeds[j];
    const std::string name = j < internal.Names.size() ? internal.Names[j] : std::string();
    double own = internal.Used.VelocityThreshold;
    double unusedWindow = internal.Used.Window;
    internal.Choices.ValuesFor(name, internal.Used, own, unusedWindow);
    joint->SetValue(r, r);
    jointName->SetValue(r, name);
    corrected->SetValue(r, internal.Choices.IsCorrected(name) ? 1 : 0);
    measured->SetValue(r, static_cast<vtkIdType>(s.MeasuredSteps));
    p50->SetValue(r, s.Percentile50);
    p90->SetValue(r, s.Percentile90);
    p99->SetValue(r, s.Percentile99);
    p999->SetValue(r, s.Percentile99_9);
    maximum->SetValue(r, s.Maximum);
    threshold->SetValue(r, own);
    above->SetValue(r, static_cast<vtkIdType>(s.StepsAboveThreshold));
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
  os << indent << "KeepInputPositions: " << this->KeepInputPositions << "\n";
  os << indent << "ListArtifacts: " << this->ListArtifacts << "\n";
  os << indent << "SummarizeSpeeds: " << this->SummarizeSpeeds << "\n";
  os << indent << "NumberOfCorrections: " << this->NumberOfCorrections << "\n";
  for (const jitter::JointChoices::Entry& e : this->Internal->Choices.Parameters())
  {
    os << indent << "JointParameters: " << e.Joint << " threshold '" << e.VelocityThreshold
       << "' window '" << e.Window << "'\n";
  }
  os << indent << "Controller: " << this->Controller.GetPointer() << "\n";
}
