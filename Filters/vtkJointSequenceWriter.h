// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkJointSequenceWriter
 * @brief   Writes every time step of a temporal vtkPolyData as one joint table.
 *
 * One row per time step, three columns per point, in the format vtkJointSequenceReader
 * reads: tab separated, or comma separated when FileName ends in `.csv`. Joint names come
 * from the point array `JointName` (Joint<i> without it), the unit from the field array
 * `LengthUnit`. Every number is written as the shortest text that reads back to the same
 * double. The table goes to a temporary file that replaces FileName only once it is
 * complete, so a failure never leaves a half-written or clobbered file.
 */
#ifndef vtkJointSequenceWriter_h
#define vtkJointSequenceWriter_h

#include "JitterCorrectionFiltersModule.h"
#include "vtkWriter.h"

#include <memory>

class JITTERCORRECTIONFILTERS_EXPORT vtkJointSequenceWriter : public vtkWriter
{
public:
  static vtkJointSequenceWriter* New();
  vtkTypeMacro(vtkJointSequenceWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write (.tsv or .txt: tab separated; .csv: comma separated).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  vtkTypeBool ProcessRequest(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkJointSequenceWriter();
  ~vtkJointSequenceWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void WriteData() override {}

  char* FileName = nullptr;

private:
  vtkJointSequenceWriter(const vtkJointSequenceWriter&) = delete;
  void operator=(const vtkJointSequenceWriter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
