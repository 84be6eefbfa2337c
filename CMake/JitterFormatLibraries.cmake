# The Debian libraries the structured formats are read and written with, gathered in one
# interface target, jitter_format_libraries, that the formats library (and its fuzzing
# copy) links: simdjson (JSON), libzip (XLSX's zip, both ways, loaded when an XLSX file is
# met), expat (XLSX's XML, read) and matio (MATLAB level 5 files, loaded when one is met); and libfmt, header-only, for the digits of the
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
pkg_check_modules(jitter_zip REQUIRED IMPORTED_TARGET GLOBAL libzip)
pkg_check_modules(jitter_matio REQUIRED IMPORTED_TARGET GLOBAL matio)
find_package(ZLIB REQUIRED)

# matio and libzip are loaded when a MAT or an XLSX file is met (MatioLibrary.cxx,
# ZipLibrary.cxx), not with every program (matio brings some 35 libraries, libzip OpenSSL's
# libcrypto): only their headers at build time, and their sonames, so that the library
# loaded is the one the headers describe. jitter_<name>_headers is that interface target,
# with JITTER_<NAME>_SONAME defined.
function(jitter_loaded_at_run_time name library)
  find_library(jitter_${name}_library NAMES ${library} HINTS ${jitter_${name}_LIBRARY_DIRS}
    REQUIRED)
  get_filename_component(real "${jitter_${name}_library}" REALPATH)
  execute_process(COMMAND "${CMAKE_OBJDUMP}" -p "${real}"
    OUTPUT_VARIABLE headers RESULT_VARIABLE status)
  string(REGEX MATCH "SONAME +([^ \n]+)" soname_line "${headers}")
  if (NOT status EQUAL 0 OR NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "cannot find the soname of ${real}")
  endif ()
  string(TOUPPER "${name}" upper)
  add_library(jitter_${name}_headers INTERFACE)
  target_include_directories(jitter_${name}_headers SYSTEM INTERFACE
    ${jitter_${name}_INCLUDE_DIRS})
  target_compile_definitions(jitter_${name}_headers INTERFACE
    "JITTER_${upper}_SONAME=\"${CMAKE_MATCH_1}\"")
  target_link_libraries(jitter_${name}_headers INTERFACE ${CMAKE_DL_LIBS})
endfunction()
jitter_loaded_at_run_time(matio matio)
jitter_loaded_at_run_time(zip zip)

add_library(jitter_format_libraries INTERFACE)
target_link_libraries(jitter_format_libraries INTERFACE
  simdjson::simdjson EXPAT::EXPAT ZLIB::ZLIB jitter_matio_headers jitter_zip_headers
  fmt::fmt-header-only)
