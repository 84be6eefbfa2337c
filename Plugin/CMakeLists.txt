# The filter's icon is a Qt resource: only a client with Qt shows it.
set(jitter_ui_resources)
if (PARAVIEW_USE_QT)
  set(jitter_ui_resources UI_RESOURCES JitterCorrection.qrc)
endif ()

paraview_add_plugin(JitterCorrection
  VERSION "${PROJECT_VERSION}"
  MODULES JitterCorrection::Filters JitterCorrection::IO
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/Correction/vtk.module"
    "${PROJECT_SOURCE_DIR}/Filters/IO/vtk.module"
  SERVER_MANAGER_XML
    JitterCorrectionFilter.xml
    JointSequenceReader.xml
    JointSequenceWriter.xml
  SOURCES JitterCorrectionPresentation.cxx JitterCorrectionPresentation.h
    JitterCorrectionThreads.cxx JitterCorrectionThreads.h
  EXTRA_INCLUDES JitterCorrectionPresentation.h JitterCorrectionThreads.h
  INITIALIZERS JitterCorrectionPresentationInitialize JitterCorrectionThreadsInitialize
  ${jitter_ui_resources})
# The core names the labels the colour legend shows.
target_link_libraries(JitterCorrection PRIVATE ParaView::RemotingServerManager
  JitterCorrectionCore jitter_warnings)
