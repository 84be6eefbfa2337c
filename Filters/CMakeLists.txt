set(classes
  vtkJitterCorrectionFilter
  vtkJointSequenceReader
  vtkJointSequenceWriter)

vtk_module_add_module(JitterCorrection::Filters
  CLASSES ${classes})
# The core is an implementation detail of the module: its headers are not part of the
# module's interface, so it is linked privately.
vtk_module_link(JitterCorrection::Filters PRIVATE JitterCorrectionCore jitter_warnings)
