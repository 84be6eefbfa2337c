# The plugin as ParaView users drive it: pvpython scripts, pvbatch and pvserver under MPI,
# the ParaView client in an Xvfb window. A missing program leaves out the tests that need
# it, with a message here; Utilities/install-dependencies.sh installs them all.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(JITTER_PVPYTHON pvpython)
find_program(JITTER_PVBATCH pvbatch)
find_program(JITTER_PVSERVER pvserver)
find_program(JITTER_MPIRUN NAMES mpirun mpiexec)
find_program(JITTER_PARAVIEW paraview)
find_program(JITTER_XVFB Xvfb)
function (jitter_require_programs tests)
  foreach (variable IN LISTS ARGN)
    if (NOT ${variable})
      message(STATUS "${variable} not found: the tests ${tests} are left out")
      set(jitter_programs_found FALSE PARENT_SCOPE)
      return ()
    endif ()
  endforeach ()
  set(jitter_programs_found TRUE PARENT_SCOPE)
endfunction ()
jitter_require_programs("pvpython.*" JITTER_PVPYTHON)
if (NOT jitter_programs_found)
  return ()
endif ()

set(plugin "$<TARGET_FILE:JitterCorrection>")
set(environment "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")
if (JITTER_SANITIZE)
  # pvpython itself is not instrumented: the sanitizer runtimes must be loaded first for
  # the instrumented plugin to load. Python and ParaView keep memory until exit on purpose,
  # so leak detection is for the C++ suites only.
  set(runtimes "")
  foreach (runtime IN ITEMS libasan.so libubsan.so)
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=${runtime}
      OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND runtimes "${path}")
  endforeach ()
  list(JOIN runtimes ":" preload)
  list(APPEND environment "LD_PRELOAD=${preload}"
    "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1" "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif ()

foreach (name IN ITEMS golden_cases writer_round_trip plugin_proxies metadata joint_choices
    toolbox_formats)
  add_test(NAME pvpython.${name}
    COMMAND "${JITTER_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py"
      "${plugin}" "${JITTER_GOLDEN_DIR}")
  set_tests_properties(pvpython.${name} PROPERTIES ENVIRONMENT "${environment}" TIMEOUT 600)
endforeach ()

# Progress through ParaView's handler, stopping, KeepInputPositions, states and traces
# loaded in a new pvpython.
add_test(NAME pvpython.progress_and_states
  COMMAND "${JITTER_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_progress_and_states.py"
    "${plugin}" "${JITTER_GOLDEN_DIR}" "${JITTER_PVPYTHON}")
set_tests_properties(pvpython.progress_and_states PROPERTIES ENVIRONMENT "${environment}"
  TIMEOUT 600)

# Found through PV_PLUGIN_PATH, with no LoadPlugin call.
add_test(NAME pvpython.plugin_path
  COMMAND "${JITTER_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_proxies.py"
    "${plugin}" "${JITTER_GOLDEN_DIR}" --from-plugin-path)
set_tests_properties(pvpython.plugin_path PROPERTIES
  ENVIRONMENT "${environment};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:JitterCorrection>" TIMEOUT 600)

# ParaView's MPI engine: pvbatch on 1, 2 and 4 processes and a 2-process pvserver must
# write the same table, bit for bit, and every process must report the global figures.
jitter_require_programs("mpi.identical_results pvbatch.batch_script" JITTER_PVBATCH
  JITTER_PVSERVER JITTER_MPIRUN)
if (jitter_programs_found)
add_test(NAME mpi.identical_results
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_identical.py"
    "${JITTER_MPIRUN}" "${JITTER_PVBATCH}" "${JITTER_PVSERVER}" "${JITTER_PVPYTHON}"
    "${plugin}" "${JITTER_GOLDEN_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/mpi")
set_tests_properties(mpi.identical_results PROPERTIES ENVIRONMENT "${environment}" TIMEOUT 900)

# The folder batch script: alone, files spread over processes, joints split over them.
add_test(NAME pvbatch.batch_script
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_batch_script.py"
    "${JITTER_MPIRUN}" "${JITTER_PVBATCH}" "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/jitter_batch.py"
    "$<TARGET_FILE:jitter-correct>" "${PROJECT_SOURCE_DIR}/Testing/Data" "${JITTER_GOLDEN_DIR}"
    "${CMAKE_CURRENT_BINARY_DIR}/batch")
set_tests_properties(pvbatch.batch_script PROPERTIES ENVIRONMENT "${environment}" TIMEOUT 900)
endif ()

# The plugin in the real ParaView client, in an Xvfb window; leaves a screenshot in the
# build tree. Not in a sanitizer build: the client and Xvfb would need the sanitizer
# runtimes preloaded too.
jitter_require_programs("gui.paraview_window pictures.make_pictures" JITTER_PARAVIEW JITTER_XVFB)
if (jitter_programs_found AND NOT JITTER_SANITIZE)
add_test(NAME gui.paraview_window
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_gui_window.py"
    "${JITTER_PARAVIEW}" "${plugin}" "${PROJECT_SOURCE_DIR}/Testing/Data/sample_recording.tsv"
    "${CMAKE_CURRENT_BINARY_DIR}/paraview-view.png" "${CMAKE_CURRENT_BINARY_DIR}/paraview-window.png"
    "$<TARGET_FILE:jitter-correct>")
set_tests_properties(gui.paraview_window PROPERTIES TIMEOUT 600)

# The documented pictures script: the line chart and the 3D view, as PNGs.
add_test(NAME pictures.make_pictures
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_pictures.py"
    "${JITTER_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Utilities/make_pictures.py" "${plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/pictures")
set_tests_properties(pictures.make_pictures PROPERTIES TIMEOUT 600)
endif ()
