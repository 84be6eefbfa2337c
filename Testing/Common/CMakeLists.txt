# Test helpers shared by the suites of every layer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(JSONCPP REQUIRED IMPORTED_TARGET jsoncpp)
add_library(JitterTestCommon STATIC C3dRecipe.cxx GoldenCases.cxx)
target_include_directories(JitterTestCommon PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(JitterTestCommon PRIVATE PkgConfig::JSONCPP jitter_warnings)
target_compile_definitions(JitterTestCommon PRIVATE JITTER_GOLDEN_DIR="${JITTER_GOLDEN_DIR}")
set_target_properties(JitterTestCommon PROPERTIES POSITION_INDEPENDENT_CODE ON)
