# The VTK-free formats library: one source file per file format, each defining one Format
# (Format.h), the registry that picks a format by content to read and by name to write
# (FormatRegistry.h), and what the formats share (TableText.h: lines, cells, numbers and
# errors naming the file and line; AtomicFile.h: files that appear whole or not at all;
# Blocks.h: how long tables are parsed and formatted in parallel; MetadataValue.h: metadata
# values between text and the typed formats; FrameFolder.h: recordings kept one pose per file).
add_library(JitterCorrectionFormats STATIC
  AtomicFile.cxx
  Blocks.cxx
  FormatRegistry.cxx
  FrameFolder.cxx
  JointTable.cxx
  MatioLibrary.cxx
  MetadataValue.cxx
  RuntimeLibrary.cxx
  ShortestNumber.cxx
  Skeleton.cxx
  TableText.cxx
  TextEncoding.cxx
  ZipLibrary.cxx
  # The formats.
  C3d.cxx
  Mat.cxx
  QualisysTsv.cxx
  ToolboxJson.cxx
  Trc.cxx
  WideTable.cxx
  Xlsx.cxx)
add_library(JitterCorrection::Formats ALIAS JitterCorrectionFormats)
target_include_directories(JitterCorrectionFormats PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
set_target_properties(JitterCorrectionFormats PROPERTIES POSITION_INDEPENDENT_CODE ON)
# A thread makes the pages of a large recording present while it is read (C3d.cxx).
find_package(Threads REQUIRED)
# Debian's libraries for the structured formats: JSON (simdjson, chosen by a benchmark,
# Documentation/Performance.md), XLSX (libzip both ways, expat to read its XML)
# and MATLAB files (matio).
include(JitterFormatLibraries)
target_link_libraries(JitterCorrectionFormats
  PUBLIC JitterCorrectionCore Threads::Threads
  PRIVATE jitter_format_libraries jitter_warnings)
