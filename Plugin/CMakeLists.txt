paraview_add_plugin(JitterCorrection
  VERSION "${PROJECT_VERSION}"
  MODULES JitterCorrection::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    JitterCorrectionFilter.xml
    JointSequenceReader.xml
    JointSequenceWriter.xml)

# The folder batch script, next to the tools, set to load the plugin built here.
file(READ "${PROJECT_SOURCE_DIR}/Apps/jitter_batch.py" jitter_batch_script)
string(REPLACE "@JITTER_PLUGIN_FILE@" "$<TARGET_FILE:JitterCorrection>" jitter_batch_script
  "${jitter_batch_script}")
file(GENERATE OUTPUT "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/jitter_batch.py"
  CONTENT "${jitter_batch_script}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/Apps/jitter_batch.py")
