# find_program(... REQUIRED) and gtest_discover_tests(DISCOVERY_MODE) need CMake 3.18.
cmake_minimum_required(VERSION 3.18)
project(JitterCorrection VERSION 1.0.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
include(CMakeDependentOption)
include(JitterCorrectionWarnings)
include(JitterCorrectionSanitizers)

# What to build. The default is everything: core, formats, VTK modules, ParaView plugin,
# tools, tests.
option(JITTER_WITH_PARAVIEW "Build the ParaView plugin (and the VTK modules through it)" ON)
cmake_dependent_option(JITTER_WITH_VTK "Build the VTK modules and the command-line tool" ON
  "NOT JITTER_WITH_PARAVIEW" ON)
option(JITTER_BUILD_TESTING "Build the test suite" ON)
set(JITTER_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data/Reference"
  CACHE PATH "Folder of the reference outputs (cases.json and the tables it names)")

# ParaView loads the plugin as a shared object that links the modules; static modules
# would be linked into the plugin instead.
option(BUILD_SHARED_LIBS "Build the VTK modules as shared libraries" ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# VTK-free layers: the algorithm core, then the formats library on top of it.
add_subdirectory(Filters/Core)
add_subdirectory(Filters/Formats)

# The VTK layer: JitterCorrection::Filters (the filter and the pipeline contract), then
# JitterCorrection::IO (reader and writer).
set(jitter_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Correction/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/IO/vtk.module")
if (JITTER_WITH_PARAVIEW)
  find_package(ParaView 5.11 REQUIRED)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    PLUGINS ${plugins})
elseif (JITTER_WITH_VTK)
  # The VTK modules alone, against any VTK 9 (stock VTK 9.1 from Debian, for instance):
  # -DJITTER_WITH_PARAVIEW=OFF -DVTK_DIR=<prefix>/lib/cmake/vtk-9.x
  find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOCore
    ParallelCore)
  vtk_module_scan(
    MODULE_FILES ${jitter_module_files}
    REQUEST_MODULES JitterCorrection::Filters JitterCorrection::IO
    PROVIDES_MODULES jitter_modules
    ENABLE_TESTS OFF)
  # Installed as a CMake package: find_package(JitterCorrection) gives the targets
  # JitterCorrection::Filters and JitterCorrection::IO.
  set(jitter_package_dir "${CMAKE_INSTALL_LIBDIR}/cmake/JitterCorrection")
  vtk_module_build(MODULES ${jitter_modules}
    INSTALL_EXPORT JitterCorrection
    TARGET_NAMESPACE JitterCorrection
    CMAKE_DESTINATION "${jitter_package_dir}"
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/JitterCorrection")
  include(CMakePackageConfigHelpers)
  configure_package_config_file(CMake/JitterCorrectionConfig.cmake.in
    "${CMAKE_BINARY_DIR}/${jitter_package_dir}/JitterCorrectionConfig.cmake"
    INSTALL_DESTINATION "${jitter_package_dir}")
  write_basic_package_version_file(
    "${CMAKE_BINARY_DIR}/${jitter_package_dir}/JitterCorrectionConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion)
  install(FILES "${CMAKE_BINARY_DIR}/${jitter_package_dir}/JitterCorrectionConfig.cmake"
    "${CMAKE_BINARY_DIR}/${jitter_package_dir}/JitterCorrectionConfigVersion.cmake"
    DESTINATION "${jitter_package_dir}")
endif ()

if (JITTER_WITH_VTK)
  add_subdirectory(Apps)
endif ()

# Tests, benchmarks and fuzzers (Testing/CMakeLists.txt has their options).
if (JITTER_BUILD_TESTING)
  enable_testing() # here, so that ctest runs from the top of the build tree
endif ()
add_subdirectory(Testing)
