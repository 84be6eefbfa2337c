// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkJointSequenceWriter
 * @brief   Writes every time step of a temporal vtkPolyData as one joint table or C3D.
 *
 * One row per time step, three columns per point, in the format vtkJointSequenceReader
 * reads: a format of the formats library chosen by FileName's extension (a wide table: tab
 * separated, or comma separated when FileName ends in `.csv`; a C3D for `.c3d`: the input's
 * `SourceFile` with only the changed samples replaced, or a new file without one). Joint names come
 * from the point array `JointName` (Joint<i> without it), the unit from the field array
 * `LengthUnit`, the metadata lines before the header from `RecordingMetadataKeys` and the arrays
 * of their values (vtkJointArrays::Metadata), in their order. Every number is written as the
 * shortest text that reads back to the same double. The table goes to a temporary file that
 * replaces FileName only once it is complete, so a failure never leaves a half-written or clobbered
 * file. Every time step is asked for in turn, unless the input hands the whole recording over with
 * the first (vtkJointSequenceReader and vtkJitterCorrectionFilter do): then one execution suffices.
 *
 * Progress is reported by rows written (progress text "Writing <file name>"). An observer
 * of the progress events may stop the writer (SetAbortExecute(1)): the temporary file is
 * removed, FileName is left as it was, and ErrorCode is vtkErrorCode::UserError, without an
 * error message.
 *
 * Distributed (Piece r of NumberOfPieces N on process r of the Controller's N, as ParaView
 * sets it on every process): each process asks for its piece, the pieces of every time
 * step are gathered on process 0 in rank order, and process 0 alone writes the whole
 * table. With pieces from vtkJointSequenceReader, the joints are in the file's order.
 */
#ifndef vtkJointSequenceWriter_h
#define vtkJointSequenceWriter_h

#include "JitterCorrectionIOModule.h"
#include "vtkSmartPointer.h" // for the controller
#include "vtkWriter.h"

#include <cstddef>
#include <memory>

class vtkDoubleArray;
class vtkJointRecordingInBlocks;
class vtkMultiProcessController;

class JITTERCORRECTIONIO_EXPORT vtkJointSequenceWriter : public vtkWriter
{
public:
  static vtkJointSequenceWriter* New();
  vtkTypeMacro(vtkJointSequenceWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write (.tsv or .txt: tab separated; .csv: comma separated; .c3d: C3D).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The piece this process asks for, of NumberOfPieces (0 of 1 by default: the whole
   * input). ParaView sets both on each process.
   */
  vtkSetClampMacro(Piece, int, 0, VTK_INT_MAX);
  vtkGetMacro(Piece, int);
  vtkSetClampMacro(NumberOfPieces, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfPieces, int);
  ///@}

  ///@{
  /**
   * The processes that gather the pieces when there is one per process; the global
   * controller by default.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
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
  int Piece = 0;
  int NumberOfPieces = 1;
  vtkSmartPointer<vtkMultiProcessController> Controller;

private:
  // What writing a step leads to. The first process, which writes, broadcasts it so
  // that every process goes on or stops with it.
  enum StepOutcome
  {
    GO_ON = 0,
    DONE = 1,
    FAILED = 2
  };
  // Writes the gathered step (on the first process).
  StepOutcome WriteStep(std::size_t step, std::size_t steps);
  // Writes `rows` rows from `step` on, row i's `count` coordinates at row + i * stride (the
  // header before the first step, the file made whole after the last); or, with `blocks`,
  // the rows of that recording, copied out a part at a time.
  StepOutcome WriteRows(std::size_t step, std::size_t rows, std::size_t steps, const double* row,
    std::size_t stride, std::size_t count, const vtkJointRecordingInBlocks* blocks = nullptr);
  // Writes every step of a recording that came whole (vtkJointRecordingKeys): DONE or
  // FAILED.
  StepOutcome WriteWhole(vtkDoubleArray* positions, int first, int total);
  StepOutcome WriteWhole(const vtkJointRecordingInBlocks* blocks);

  vtkJointSequenceWriter(const vtkJointSequenceWriter&) = delete;
  void operator=(const vtkJointSequenceWriter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
