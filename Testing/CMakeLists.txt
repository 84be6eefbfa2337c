# The test suites of every layer, the benchmarks and the fuzzers.
cmake_dependent_option(JITTER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON
  "JITTER_WITH_VTK" OFF)
option(JITTER_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if (JITTER_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
if (JITTER_BUILD_FUZZERS)
  add_subdirectory(Fuzz)
endif ()
if (NOT JITTER_BUILD_TESTING)
  return ()
endif ()

find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(Common)
add_subdirectory(Core)
add_subdirectory(Formats)
if (JITTER_WITH_VTK)
  add_subdirectory(Filters)
  add_subdirectory(Apps)
endif ()
if (JITTER_WITH_PARAVIEW)
  add_subdirectory(Python)
endif ()

# The C++ suites under valgrind's memcheck as well (not in a sanitizer build: the two do
# not mix). Any invalid access, use of uninitialised memory or definite leak fails.
find_program(JITTER_VALGRIND valgrind)
if (NOT JITTER_VALGRIND)
  message(STATUS "valgrind not found: the memcheck tests are left out")
elseif (NOT JITTER_SANITIZE)
  set(memcheck "${JITTER_VALGRIND}" --tool=memcheck --error-exitcode=99 --leak-check=full
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
    --track-origins=yes --quiet --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/memcheck.supp)
  add_test(NAME memcheck.core COMMAND ${memcheck} $<TARGET_FILE:JitterCoreTests>)
  set_tests_properties(memcheck.core PROPERTIES TIMEOUT 1200 LABELS memcheck)
  add_test(NAME memcheck.formats COMMAND ${memcheck} $<TARGET_FILE:JitterFormatsTests>)
  set_tests_properties(memcheck.formats PROPERTIES TIMEOUT 1200 LABELS memcheck)
  if (JITTER_WITH_VTK)
    # Without the golden cases saved in every format (thousands of files, minutes under
    # valgrind): the formats' own code is checked by memcheck.formats, those runs by ASan.
    add_test(NAME memcheck.filters COMMAND ${memcheck} $<TARGET_FILE:JitterFilterTests>
      --gtest_filter=-EveryCase/FormatsGolden.*)
    set_tests_properties(memcheck.filters PROPERTIES TIMEOUT 1800 LABELS memcheck)
    add_test(NAME memcheck.tool
      COMMAND ${memcheck} $<TARGET_FILE:jitter-correct>
        "${PROJECT_SOURCE_DIR}/Testing/Data/sample_recording_qtm.tsv"
        "${CMAKE_CURRENT_BINARY_DIR}/memcheck-out.tsv" --method cubic --zeros-missing)
    set_tests_properties(memcheck.tool PROPERTIES TIMEOUT 1200 LABELS memcheck)
  endif ()
endif ()
