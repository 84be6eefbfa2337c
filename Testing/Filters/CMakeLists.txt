add_executable(JitterFilterTests
  FilterPipelineTest.cxx
  FilterGoldenTest.cxx
  JointSequenceIOTest.cxx
  PipelineTestUtilities.cxx)
target_link_libraries(JitterFilterTests PRIVATE
  JitterCorrection::Filters
  JitterCorrectionCore
  JitterTestCommon
  jitter_warnings
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  GTest::gtest_main)
gtest_discover_tests(JitterFilterTests DISCOVERY_TIMEOUT 60)
