paraview_add_plugin(JitterCorrection
  VERSION "${PROJECT_VERSION}"
  MODULES JitterCorrection::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    JitterCorrectionFilter.xml
    JointSequenceReader.xml
    JointSequenceWriter.xml)
