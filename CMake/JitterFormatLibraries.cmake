# The Debian libraries the structured formats are read and written with, gathered in one
# interface target, jitter_format_libraries, that the formats library (and its fuzzing
# copy) links: simdjson (JSON), libzip (XLSX's zip, both ways), expat (XLSX's XML, read)
# and matio (MATLAB level 5 files); and libfmt, header-only, for the digits of the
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
pkg_check_modules(jitter_matio REQUIRED IMPORTED_TARGET matio)
add_library(jitter_format_libraries INTERFACE)
target_link_libraries(jitter_format_libraries INTERFACE
  simdjson::simdjson PkgConfig::jitter_zip EXPAT::EXPAT PkgConfig::jitter_matio
  fmt::fmt-header-only)
