cmake_minimum_required(VERSION 3.16)
project(JitterCorrection VERSION 1.0.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
include(JitterCorrectionWarnings)

option(JITTER_BUILD_TESTING "Build the test suite" ON)
set(JITTER_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/golden"
  CACHE PATH "Folder of the reference outputs (cases.json and the tables it names)")

# A plugin's modules are built static unless shared libraries are asked for; ParaView
# loads the plugin as a shared object that links the module.
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(ParaView 5.11 REQUIRED)

add_subdirectory(Filters/Core)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS ${plugins}
  AUTOLOAD ${plugins})

add_subdirectory(Apps)

if (JITTER_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
