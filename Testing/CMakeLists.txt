find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(Common)
add_subdirectory(Core)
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
if (JITTER_VALGRIND AND NOT JITTER_SANITIZE)
  set(memcheck "${JITTER_VALGRIND}" --tool=memcheck --error-exitcode=99 --leak-check=full
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
    --track-origins=yes --quiet)
  add_test(NAME memcheck.core COMMAND ${memcheck} $<TARGET_FILE:JitterCoreTests>)
  set_tests_properties(memcheck.core PROPERTIES TIMEOUT 1200 LABELS memcheck)
  if (JITTER_WITH_VTK)
    add_test(NAME memcheck.filters COMMAND ${memcheck} $<TARGET_FILE:JitterFilterTests>)
    set_tests_properties(memcheck.filters PROPERTIES TIMEOUT 1800 LABELS memcheck)
    add_test(NAME memcheck.tool
      COMMAND ${memcheck} $<TARGET_FILE:jitter-correct>
        "${PROJECT_SOURCE_DIR}/Testing/Data/sample_recording_qtm.tsv"
        "${CMAKE_CURRENT_BINARY_DIR}/memcheck-out.tsv" --method cubic --zeros-missing)
    set_tests_properties(memcheck.tool PROPERTIES TIMEOUT 1200 LABELS memcheck)
  endif ()
endif ()
