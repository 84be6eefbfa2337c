# jitter-correct: the command-line tool, a plain VTK pipeline of the module's classes.
add_executable(jitter-correct JitterCorrectMain.cxx JitterCorrectOptions.cxx)
target_link_libraries(jitter-correct PRIVATE
  JitterCorrection::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  jitter_warnings)
target_compile_definitions(jitter-correct PRIVATE
  JITTER_VERSION="${PROJECT_VERSION}")
install(TARGETS jitter-correct RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
