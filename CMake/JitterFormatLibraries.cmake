# The Debian libraries the structured formats are read and written with, gathered in one
# interface target, jitter_format_libraries, that the formats library (and its fuzzing
# copy) links: simdjson (JSON), libzip (XLSX's zip, both ways), expat (XLSX's XML, read)
# and matio (MATLAB level 5 files, loaded when one is met); and libfmt, header-only, for the digits of the
# shortest text of a double (ShortestNumber.cxx). install-dependencies.sh installs them. XLSX is not
# written with libxlsxwriter: it prints numbers with 16 significant digits, which do not
# always read back to the same double (Xlsx.cxx).
if (TARGET jitter_format_libraries)
  return()
endif ()
find_package(simdjson REQUIRED CONFIG)
# Dragonbox's entry point (fmt::detail::dragonbox::to_decimal) is as fmt 9 and 10 have it.
find_package(fmt 9 REQUIRED CONFIG)
if (fmt_VERSION VERSION_GREATER_EQUAL 11)
  message(FATAL_ERROR "libfmt ${fmt_VERSION}: ShortestNumber.cxx needs fmt 9 or 10")
endif ()
find_package(EXPAT REQUIRED)
find_package(PkgConfig REQUIRED)
# libzip through pkg-config: Debian's CMake package of it wants its command-line tools.
pkg_check_modules(jitter_zip REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(jitter_matio REQUIRED IMPORTED_TARGET GLOBAL matio)
# matio is loaded when a MAT file is met (MatioLibrary.cxx): only its headers at build time,
# and its soname, so that the library loaded is the one the headers describe.
find_package(ZLIB REQUIRED)
find_library(jitter_matio_library NAMES matio HINTS ${jitter_matio_LIBRARY_DIRS} REQUIRED)
get_filename_component(jitter_matio_real "${jitter_matio_library}" REALPATH)
execute_process(COMMAND "${CMAKE_OBJDUMP}" -p "${jitter_matio_real}"
  OUTPUT_VARIABLE jitter_matio_headers RESULT_VARIABLE jitter_matio_objdump)
string(REGEX MATCH "SONAME +([^ \n]+)" jitter_matio_soname_line "${jitter_matio_headers}")
if (NOT jitter_matio_objdump EQUAL 0 OR NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "cannot find the soname of ${jitter_matio_real}")
endif ()
set(JITTER_MATIO_SONAME "${CMAKE_MATCH_1}" CACHE INTERNAL "matio's soname")
add_library(jitter_matio_headers INTERFACE)
target_include_directories(jitter_matio_headers SYSTEM INTERFACE ${jitter_matio_INCLUDE_DIRS})
target_compile_definitions(jitter_matio_headers INTERFACE
  "JITTER_MATIO_SONAME=\"${JITTER_MATIO_SONAME}\"")
target_link_libraries(jitter_matio_headers INTERFACE ${CMAKE_DL_LIBS})
add_library(jitter_format_libraries INTERFACE)
target_link_libraries(jitter_format_libraries INTERFACE
  simdjson::simdjson PkgConfig::jitter_zip EXPAT::EXPAT ZLIB::ZLIB jitter_matio_headers
  fmt::fmt-header-only)
