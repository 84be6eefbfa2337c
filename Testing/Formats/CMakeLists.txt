add_executable(JitterFormatsTests
  BlockParsingTest.cxx
  C3dTest.cxx
  FormatRegistryTest.cxx
  FormatsTest.cxx
  JointTableTest.cxx
  MatTest.cxx
  MetadataTest.cxx
  ShortestNumberTest.cxx
  TableTextTest.cxx
  ToolboxJsonTest.cxx
  XlsxTest.cxx)
target_link_libraries(JitterFormatsTests PRIVATE
  JitterCorrectionFormats JitterTestCommon jitter_warnings GTest::gtest_main
  # MatTest.cxx and XlsxTest.cxx make their files with matio and libzip themselves.
  PkgConfig::jitter_matio PkgConfig::jitter_zip)
target_compile_definitions(JitterFormatsTests PRIVATE
  JITTER_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
# Listed when ctest runs, not when the program is built: building never needs test data.
gtest_discover_tests(JitterFormatsTests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
