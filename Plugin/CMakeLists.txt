# The filter's icon is a Qt resource: only a client with Qt shows it.
set(jitter_ui_resources)
if (PARAVIEW_USE_QT)
  set(jitter_ui_resources UI_RESOURCES JitterCorrection.qrc)
endif ()

paraview_add_plugin(JitterCorrection
  VERSION "${PROJECT_VERSION}"
  MODULES JitterCorrection::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    JitterCorrectionFilter.xml
    JointSequenceReader.xml
    JointSequenceWriter.xml
  SOURCES JitterCorrectionPresentation.cxx JitterCorrectionPresentation.h
  EXTRA_INCLUDES JitterCorrectionPresentation.h
  INITIALIZERS JitterCorrectionPresentationInitialize
  ${jitter_ui_resources})
target_link_libraries(JitterCorrection PRIVATE ParaView::RemotingServerManager jitter_warnings)

# The folder batch script, next to the tools, set to load the plugin built here.
file(READ "${PROJECT_SOURCE_DIR}/Apps/jitter_batch.py" jitter_batch_script)
string(REPLACE "@JITTER_PLUGIN_FILE@" "$<TARGET_FILE:JitterCorrection>" jitter_batch_script
  "${jitter_batch_script}")
file(GENERATE OUTPUT "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/jitter_batch.py"
  CONTENT "${jitter_batch_script}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/Apps/jitter_batch.py")
