# The VTK module JitterCorrection::IO: the reader and the writer of joint recordings, thin
# adapters between the pipeline and the formats library.
vtk_module_add_module(JitterCorrection::IO
  CLASSES
    vtkJointSequenceReader
    vtkJointSequenceWriter
  SOURCES
    SmpBlocks.cxx
  PRIVATE_HEADERS
    SmpBlocks.h)
vtk_module_link(JitterCorrection::IO PRIVATE JitterCorrectionFormats jitter_warnings)
