// SPDX-License-Identifier: BSD-3-Clause
// correct-take INPUT OUTPUT: reader -> filter -> writer, then the totals on stdout.
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: correct-take INPUT OUTPUT\n";
    return 2;
  }
  vtkNew<vtkJointSequenceReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkJitterCorrectionFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetVelocityThreshold(1.0);
  filter->SetWindow(5);
  vtkNew<vtkJointSequenceWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(argv[2]);
  if (!writer->Write())
  {
    return 1;
  }
  vtkFieldData* totals = filter->GetOutput()->GetFieldData();
  for (const char* name : { "NumberOfJumps", "NumberOfTwitches", "NumberOfCorrectedPoints" })
  {
    std::cout << name << "=" << vtkIdTypeArray::SafeDownCast(totals->GetArray(name))->GetValue(0)
              << "\n";
  }
  return 0;
}
