add_executable(JitterCoreTests
  CorrectionRulesTest.cxx
  EffectiveWindowTest.cxx
  GoldenCasesTest.cxx
  InterpolantsTest.cxx
  MissingDataTest.cxx
  JointTableTest.cxx)
target_link_libraries(JitterCoreTests PRIVATE
  JitterCorrectionCore JitterTestCommon jitter_warnings GTest::gtest_main)
gtest_discover_tests(JitterCoreTests DISCOVERY_TIMEOUT 60)
