add_executable(JitterCoreTests
  BackgroundThreadTest.cxx
  CorrectionRulesTest.cxx
  EffectiveWindowTest.cxx
  GoldenCasesTest.cxx
  HeapPagesTest.cxx
  InterpolantsTest.cxx
  JointSettingsTest.cxx
  PositionLayoutTest.cxx
  PreparedCorrectionTest.cxx
  Interp1dKindsTest.cxx
  MissingDataTest.cxx
  ProcessingStepsTest.cxx
  ReinterpolationTest.cxx
  SpeedSummaryTest.cxx
  TablesTest.cxx
  ThreadPaceTest.cxx
  WorkerThreadsTest.cxx
  "${PROJECT_SOURCE_DIR}/Testing/Common/ReferenceDataTest.cxx")
target_link_libraries(JitterCoreTests PRIVATE
  # The reference cases are tables: read with the formats library.
  JitterCorrectionCore JitterCorrectionFormats JitterTestCommon jitter_warnings GTest::gtest_main)
target_compile_definitions(JitterCoreTests PRIVATE
  JITTER_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
# Listed when ctest runs, not when the program is built: building never needs test data.
gtest_discover_tests(JitterCoreTests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
