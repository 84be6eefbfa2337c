# The VTK module JitterCorrection::Filters: the correction filter, and the pipeline contract
# that JitterCorrection::IO follows too (array names, the whole-recording keys, the
# processes of a distributed run).
vtk_module_add_module(JitterCorrection::Filters
  CLASSES
    vtkJitterCorrectionFilter
    vtkJointArrays
    vtkJointRecordingKeys
  # The whole input of the filter, gathered from its time steps.
  SOURCES ExecutionProgress.cxx ProcessGroup.cxx SmpThreads.cxx vtkGatheredRecording.cxx
    vtkJointRecordingInBlocks.cxx
  HEADERS ProcessGroup.h SmpThreads.h
  # Used by JitterCorrection::IO's sources too, never by a header of either module.
  PRIVATE_HEADERS ExecutionProgress.h vtkGatheredRecording.h vtkJointRecordingInBlocks.h)
# The core is an implementation detail of the module: its headers are not part of the
# module's interface, so it is linked privately.
vtk_module_link(JitterCorrection::Filters PRIVATE JitterCorrectionCore jitter_warnings)
