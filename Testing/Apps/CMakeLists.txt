find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.jitter_correct
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_jitter_correct.py"
    "$<TARGET_FILE:jitter-correct>" "${JITTER_GOLDEN_DIR}")
set_tests_properties(cli.jitter_correct PROPERTIES TIMEOUT 600)
add_test(NAME cli.bad_input
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.py"
    "$<TARGET_FILE:jitter-correct>")
set_tests_properties(cli.bad_input PROPERTIES TIMEOUT 600)
