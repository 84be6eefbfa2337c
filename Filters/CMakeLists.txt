set(classes
  vtkJitterCorrectionFilter
  vtkJointSequenceReader
  vtkJointSequenceWriter)

vtk_module_add_module(JitterCorrection::Filters
  CLASSES ${classes}
  # What the filter and the writer do together across MPI processes.
  SOURCES ProcessGroup.cxx vtkJointRecordingKeys.cxx
  # The whole recording passed beside one time step between the module's own classes.
  PRIVATE_HEADERS ProcessGroup.h vtkJointRecordingKeys.h)
# The core is an implementation detail of the module: its headers are not part of the
# module's interface, so it is linked privately.
vtk_module_link(JitterCorrection::Filters PRIVATE JitterCorrectionCore jitter_warnings)
