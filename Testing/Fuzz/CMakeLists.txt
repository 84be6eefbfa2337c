# libFuzzer targets, one per parser entry point, the correction and the command line.
# Built by a clang tree of their own (see Utilities/run-fuzzers.sh): every target is
# instrumented with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g)

function (jitter_add_fuzzer name source)
  add_executable(${name} ${source} ${ARGN})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_link_libraries(${name} PRIVATE JitterCorrectionFuzzCore)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
endfunction ()

# The core again, instrumented (the regular library is not).
get_target_property(core_sources JitterCorrectionCore SOURCES)
list(TRANSFORM core_sources PREPEND "${PROJECT_SOURCE_DIR}/Filters/Core/")
add_library(JitterCorrectionFuzzCore STATIC ${core_sources})
target_include_directories(JitterCorrectionFuzzCore PUBLIC "${PROJECT_SOURCE_DIR}/Filters/Core")
target_compile_options(JitterCorrectionFuzzCore PRIVATE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)

jitter_add_fuzzer(fuzz_wide_table FuzzJointTable.cxx)
target_compile_definitions(fuzz_wide_table PRIVATE JITTER_FUZZ_FORMAT=0)
jitter_add_fuzzer(fuzz_qualisys_tsv FuzzJointTable.cxx)
target_compile_definitions(fuzz_qualisys_tsv PRIVATE JITTER_FUZZ_FORMAT=1)
jitter_add_fuzzer(fuzz_trc FuzzJointTable.cxx)
target_compile_definitions(fuzz_trc PRIVATE JITTER_FUZZ_FORMAT=2)
jitter_add_fuzzer(fuzz_any_table FuzzJointTable.cxx)
target_compile_definitions(fuzz_any_table PRIVATE JITTER_FUZZ_FORMAT=3)
jitter_add_fuzzer(fuzz_correction FuzzCorrection.cxx)
jitter_add_fuzzer(fuzz_reinterpolation FuzzReinterpolation.cxx)
jitter_add_fuzzer(fuzz_options FuzzOptions.cxx "${PROJECT_SOURCE_DIR}/Apps/JitterCorrectOptions.cxx")
target_include_directories(fuzz_options PRIVATE "${PROJECT_SOURCE_DIR}/Apps")
