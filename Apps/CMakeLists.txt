# jitter-correct: the command-line tool, a plain VTK pipeline of the modules' classes.
add_executable(jitter-correct JitterCorrectMain.cxx JitterCorrectOptions.cxx JointParametersFile.cxx
  ProgressLine.cxx SpeedPercentilesText.cxx)
target_link_libraries(jitter-correct PRIVATE
  JitterCorrection::Filters
  JitterCorrection::IO
  JitterCorrectionCore # the names of the methods and units the options take
  JitterCorrectionFormats # the speed table is written as the recording is, whole or not at all
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  jitter_warnings)
target_compile_definitions(jitter-correct PRIVATE
  JITTER_VERSION="${PROJECT_VERSION}")
install(TARGETS jitter-correct RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The folder batch script for pvbatch, next to the tools, set to load the plugin built here.
if (JITTER_WITH_PARAVIEW)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/jitter_batch.py" jitter_batch_script)
  string(REPLACE "@JITTER_PLUGIN_FILE@" "$<TARGET_FILE:JitterCorrection>" jitter_batch_script
    "${jitter_batch_script}")
  file(GENERATE OUTPUT "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/jitter_batch.py"
    CONTENT "${jitter_batch_script}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/jitter_batch.py")
endif ()
