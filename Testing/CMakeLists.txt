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
# not mix). Any invalid access, use of uninitialised memory or definite leak fails. Without
# --track-origins, which finds the same errors at half the speed: to see where an
# uninitialised value came from, run the failing test again with it.
find_program(JITTER_VALGRIND valgrind)
if (NOT JITTER_VALGRIND)
  message(STATUS "valgrind not found: the memcheck tests are left out")
elseif (NOT JITTER_SANITIZE)
  set(memcheck "${JITTER_VALGRIND}" --tool=memcheck --error-exitcode=99 --leak-check=full
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
    --quiet --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/memcheck.supp)
  # A GoogleTest suite under memcheck in SHARDS parts (GoogleTest's own sharding), so that
  # the cores share it. A fourth argument, a GoogleTest filter, chooses its tests.
  function (jitter_add_memcheck_suite name target shards)
    set(arguments)
    if (ARGC GREATER 3)
      set(arguments "--gtest_filter=${ARGV3}")
    endif ()
    math(EXPR last "${shards} - 1")
    foreach (shard RANGE ${last})
      add_test(NAME memcheck.${name}.${shard}
        COMMAND ${memcheck} $<TARGET_FILE:${target}> ${arguments})
      set_tests_properties(memcheck.${name}.${shard} PROPERTIES TIMEOUT 1200 LABELS memcheck
        ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${shard}")
    endforeach ()
  endfunction ()
  jitter_add_memcheck_suite(core JitterCoreTests 1)
  jitter_add_memcheck_suite(formats JitterFormatsTests 2)
  if (JITTER_WITH_VTK)
    # Without the golden cases saved in every format (thousands of files, minutes under
    # valgrind): the formats' own code is checked by memcheck.formats, those runs by ASan.
    # Without the runs that compare thread counts either: valgrind runs one thread at a
    # time, so they would only repeat, a hundred times slower, what the others check; they
    # run natively and under ASan.
    string(CONCAT left_out "-EveryCase/FormatsGolden.*"
      ":Threads/PropertyChangeOnThreads.*"
      ":FilterPipeline.SameResultWhateverTheNumberOfThreads")
    jitter_add_memcheck_suite(filters JitterFilterTests 3 "${left_out}")
    add_test(NAME memcheck.tool
      COMMAND ${memcheck} $<TARGET_FILE:jitter-correct>
        "${PROJECT_SOURCE_DIR}/Testing/Data/sample_recording_qtm.tsv"
        "${CMAKE_CURRENT_BINARY_DIR}/memcheck-out.tsv" --method cubic --zeros-missing)
    set_tests_properties(memcheck.tool PROPERTIES TIMEOUT 1200 LABELS memcheck)
  endif ()
endif ()
