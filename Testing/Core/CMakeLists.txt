add_executable(JitterCoreTests
  CorrectionRulesTest.cxx
  EffectiveWindowTest.cxx
  FormatsTest.cxx
  GoldenCasesTest.cxx
  InterpolantsTest.cxx
  MissingDataTest.cxx
  ReinterpolationTest.cxx
  JointTableTest.cxx)
target_link_libraries(JitterCoreTests PRIVATE
  JitterCorrectionCore JitterTestCommon jitter_warnings GTest::gtest_main)
target_compile_definitions(JitterCoreTests PRIVATE
  JITTER_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
gtest_discover_tests(JitterCoreTests DISCOVERY_TIMEOUT 60)
