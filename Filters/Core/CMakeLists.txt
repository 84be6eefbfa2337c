# The VTK-free algorithm core: detection, correction, windows, re-interpolation and the
# interpolants, in plain C++17, with no file I/O. Static and position-independent so that
# the formats library, the VTK modules, the tests and the tools all link the same code.
add_library(JitterCorrectionCore STATIC
  BackgroundThread.cxx
  EffectiveWindow.cxx
  Events.cxx
  HeapPages.cxx
  HugePages.cxx
  InPlaceCorrection.cxx
  PositionLayout.cxx
  Interpolants.cxx
  JointChoices.cxx
  Methods.cxx
  ParameterChecks.cxx
  ProcessingSteps.cxx
  ReferenceCorrection.cxx
  Reinterpolation.cxx
  SpeedSummary.cxx
  Speeds.cxx
  ThreadPace.cxx
  UndoLog.cxx
  Units.cxx
  WorkerThreads.cxx)
add_library(JitterCorrection::Core ALIAS JitterCorrectionCore)
target_include_directories(JitterCorrectionCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_compile_features(JitterCorrectionCore PUBLIC cxx_std_17)
set_target_properties(JitterCorrectionCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(Threads REQUIRED)
target_link_libraries(JitterCorrectionCore PUBLIC Threads::Threads PRIVATE jitter_warnings)
