add_executable(JitterFilterTests
  C3dPipelineTest.cxx
  FilterPipelineTest.cxx
  FilterGoldenTest.cxx
  FiltersInBetweenTest.cxx
  FormatsGoldenTest.cxx
  JointArraysTest.cxx
  JointChoicesPipelineTest.cxx
  JointSequenceIOTest.cxx
  MessagesPipelineTest.cxx
  MetadataPipelineTest.cxx
  PiecesTest.cxx
  ProgressAndStopTest.cxx
  PropertyChangeThreadsTest.cxx
  SmpThreadsTest.cxx
  SpeedPercentilesPipelineTest.cxx
  PipelineTestUtilities.cxx
  "${PROJECT_SOURCE_DIR}/Testing/Common/ReferenceDataTest.cxx")
target_link_libraries(JitterFilterTests PRIVATE
  JitterCorrection::Filters
  JitterCorrection::IO
  JitterCorrectionFormats
  JitterTestCommon
  jitter_warnings
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::ParallelCore
  GTest::gtest_main)
target_compile_definitions(JitterFilterTests PRIVATE
  JITTER_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
gtest_discover_tests(JitterFilterTests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
