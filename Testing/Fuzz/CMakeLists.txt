# libFuzzer targets, one per parser entry point, the correction, the writers' numbers and
# the command line.
# Built by a clang tree of their own (see Utilities/run-fuzzers.sh): every target is
# instrumented with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g)

function (jitter_add_fuzzer name source)
  add_executable(${name} ${source} ${ARGN})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_link_libraries(${name} PRIVATE JitterCorrectionFuzzCore)
endfunction ()

# The core and the formats again, instrumented (the regular libraries are not).
get_target_property(core_sources JitterCorrectionCore SOURCES)
list(TRANSFORM core_sources PREPEND "${PROJECT_SOURCE_DIR}/Filters/Core/")
get_target_property(format_sources JitterCorrectionFormats SOURCES)
list(TRANSFORM format_sources PREPEND "${PROJECT_SOURCE_DIR}/Filters/Formats/")
add_library(JitterCorrectionFuzzCore STATIC ${core_sources} ${format_sources})
target_include_directories(JitterCorrectionFuzzCore PUBLIC "${PROJECT_SOURCE_DIR}/Filters/Core"
  "${PROJECT_SOURCE_DIR}/Filters/Formats")
target_compile_options(JitterCorrectionFuzzCore PRIVATE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
include(JitterFormatLibraries)
find_package(Threads REQUIRED)
target_link_libraries(JitterCorrectionFuzzCore PUBLIC jitter_format_libraries Threads::Threads)

# One target per format (its Format, Format.h), and one through the registry's detection.
function (jitter_add_format_fuzzer name format)
  jitter_add_fuzzer(${name} FuzzJointTable.cxx)
  target_compile_definitions(${name} PRIVATE JITTER_FUZZ_FORMAT=${format})
endfunction ()
jitter_add_format_fuzzer(fuzz_wide_table WideTableFormat)
jitter_add_format_fuzzer(fuzz_qualisys_tsv QualisysTsvFormat)
jitter_add_format_fuzzer(fuzz_trc TrcFormat)
jitter_add_format_fuzzer(fuzz_c3d C3dFormat)
jitter_add_format_fuzzer(fuzz_toolbox_json ToolboxJsonFormat)
jitter_add_format_fuzzer(fuzz_xlsx XlsxFormat)
jitter_add_format_fuzzer(fuzz_mat MatFormat)
jitter_add_fuzzer(fuzz_any_table FuzzJointTable.cxx)
jitter_add_fuzzer(fuzz_correction FuzzCorrection.cxx)
jitter_add_fuzzer(fuzz_reinterpolation FuzzReinterpolation.cxx)
jitter_add_fuzzer(fuzz_shortest_number FuzzShortestNumber.cxx)
jitter_add_fuzzer(fuzz_options FuzzOptions.cxx "${PROJECT_SOURCE_DIR}/Apps/JitterCorrectOptions.cxx")
target_include_directories(fuzz_options PRIVATE "${PROJECT_SOURCE_DIR}/Apps")
