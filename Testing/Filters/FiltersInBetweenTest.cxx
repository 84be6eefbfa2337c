// SPDX-License-Identifier: BSD-3-Clause
// Filters between the reader and the correction filter. ParaView puts a pass-through
// filter after every source: the recording must still come whole with the first step
// through it, and must not through a filter that changes the points or the time.
#include "GoldenCases.h"
#include "PipelineTestUtilities.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{

// Hands its input on: as it is (a shallow copy, as ParaView's own filter does), with the
// points copied, or with every time doubled (exactly, and exactly back upstream).
class PassOn : public vtkPolyDataAlgorithm
{
public:
  enum Mode
  {
    ShallowCopy,
    CopyPoints,
    DoubleTime
  };
  static PassOn* New();
  vtkTypeMacro(PassOn, vtkPolyDataAlgorithm);
  Mode How = ShallowCopy;

protected:
  int RequestInformation(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    if (this->How == DoubleTime && inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
    {
      std::vector<double> times(inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
        inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) +
          inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
      for (double& t : times)
      {
        t *= 2.0;
      }
      outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
        static_cast<int>(times.size()));
      const double range[2] = { times.front(), times.back() };
      outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
    return 1;
  }
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    if (this->How == DoubleTime &&
        outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
        outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) / 2.0);
    }
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    output->ShallowCopy(input);
    if (this->How == CopyPoints)
    {
      vtkNew<vtkPoints> points;
      points->SetDataType(input->GetPoints()->GetDataType());
      points->DeepCopy(input->GetPoints());
      output->SetPoints(points);
    }
    return 1;
  }
};
vtkStandardNewMacro(PassOn);

using jitter_testing::ExecutionCounter;

// Every point of the filter's output at each of `times`, in order.
std::vector<double> Trajectories(vtkAlgorithm* filter, const std::vector<double>& times)
{
  std::vector<double> all;
  for (double t : times)
  {
    filter->UpdateTimeStep(t);
    vtkDataArray* points =
      vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))->GetPoints()->GetData();
    for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
    {
      const double* p = points->GetTuple3(i);
      all.insert(all.end(), p, p + 3);
    }
  }
  return all;
}

struct CorrectionRun
{
  int ReaderExecutions = 0;
  std::vector<double> Output;
};

// Reader -> (a PassOn in `how`, or none) -> correction; the output at each input time.
CorrectionRun Correct(const PassOn::Mode* how)
{
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName((jitter_testing::GoldenDirectory() + "/steady30.tsv").c_str());
  vtkNew<ExecutionCounter> runs;
  reader->AddObserver(vtkCommand::StartEvent, runs);
  vtkNew<PassOn> between;
  vtkNew<vtkJitterCorrectionFilter> filter;
  if (how)
  {
    between->How = *how;
    if (*how == PassOn::DoubleTime)
    {
      // Speeds halve with doubled times: so does the threshold, for the same decisions.
      filter->SetVelocityThreshold(filter->GetVelocityThreshold() / 2.0);
    }
    between->SetInputConnection(reader->GetOutputPort());
    filter->SetInputConnection(between->GetOutputPort());
  }
  else
  {
    filter->SetInputConnection(reader->GetOutputPort());
  }
  filter->UpdateInformation();
  vtkInformation* info = filter->GetOutputInformation(0);
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const std::vector<double> times(
    steps, steps + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  filter->UpdateTimeStep(times.front());
  CorrectionRun run;
  run.ReaderExecutions = runs->Count;
  run.Output = Trajectories(filter, times);
  return run;
}

} // namespace

TEST(FiltersInBetween, APassThroughKeepsTheRecordingWhole)
{
  const CorrectionRun direct = Correct(nullptr);
  const PassOn::Mode shallow = PassOn::ShallowCopy;
  const CorrectionRun through = Correct(&shallow);
  EXPECT_EQ(direct.ReaderExecutions, 1);
  EXPECT_EQ(through.ReaderExecutions, 1);
  ASSERT_EQ(through.Output.size(), 400u * 5u * 3u);
  EXPECT_EQ(through.Output, direct.Output);
}

TEST(FiltersInBetween, NewPointsOrShiftedTimesAreTakenStepByStep)
{
  // The recording attached to the reader's output is not what these filters output, so
  // the correction takes their output one step at a time, and gives the same result (with
  // doubled times and a halved threshold too: every number is scaled by a power of two).
  const CorrectionRun direct = Correct(nullptr);
  for (PassOn::Mode how : { PassOn::CopyPoints, PassOn::DoubleTime })
  {
    const CorrectionRun through = Correct(&how);
    EXPECT_EQ(through.ReaderExecutions, 400) << "mode " << how;
    EXPECT_EQ(through.Output, direct.Output) << "mode " << how;
  }
}
