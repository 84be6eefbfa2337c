# The VTK-free algorithm core: detection, correction and joint-table I/O in plain C++17.
# Static and position-independent so that the VTK module, the tests and the command-line
# tool all link the same code.
add_library(JitterCorrectionCore STATIC
  EffectiveWindow.cxx
  JitterCorrector.cxx
  JointTable.cxx
  JointTableParser.cxx
  JointTableWriter.cxx
  Interpolants.cxx
  QualisysTsvParser.cxx
  Reinterpolation.cxx
  Skeleton.cxx
  TableText.cxx
  TrcParser.cxx
  WideTableParser.cxx)
add_library(JitterCorrection::Core ALIAS JitterCorrectionCore)
target_include_directories(JitterCorrectionCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_compile_features(JitterCorrectionCore PUBLIC cxx_std_17)
set_target_properties(JitterCorrectionCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(JitterCorrectionCore PRIVATE jitter_warnings)
