find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.jitter_correct
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_jitter_correct.py"
    "$<TARGET_FILE:jitter-correct>" "${JITTER_GOLDEN_DIR}")
set_tests_properties(cli.jitter_correct PROPERTIES TIMEOUT 600)
add_test(NAME cli.bad_input
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.py"
    "$<TARGET_FILE:jitter-correct>")
set_tests_properties(cli.bad_input PROPERTIES TIMEOUT 600)

# An application of its own, built against an install of this project (VTK builds only:
# the ParaView build ships the module inside the plugin).
if (NOT JITTER_WITH_PARAVIEW)
  add_test(NAME cmake.find_package_consumer
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/Consumer/test_consumer.py"
      "${CMAKE_COMMAND}" "${PROJECT_BINARY_DIR}" "${VTK_DIR}"
      "${PROJECT_SOURCE_DIR}/Testing/Data/sample_recording.tsv"
      "${CMAKE_CURRENT_BINARY_DIR}/consumer")
  set_tests_properties(cmake.find_package_consumer PROPERTIES TIMEOUT 900)
endif ()

# The reference toolbox's formats both ways: files laid out as it writes them, and ours read
# as its loaders read them (json, openpyxl, scipy, which install-dependencies.sh installs).
# Debian's own interpreter, for which python3-openpyxl and python3-scipy are installed (a
# python3 earlier on the PATH, from pyenv say, does not see them).
find_program(JITTER_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if (NOT JITTER_DEBIAN_PYTHON)
  set(JITTER_DEBIAN_PYTHON "${Python3_EXECUTABLE}")
endif ()
add_test(NAME cli.toolbox_files
  COMMAND "${JITTER_DEBIAN_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_toolbox_files.py"
    "$<TARGET_FILE:jitter-correct>")
set_tests_properties(cli.toolbox_files PROPERTIES TIMEOUT 600)
