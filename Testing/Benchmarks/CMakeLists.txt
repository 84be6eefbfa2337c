# Google Benchmark programs: built with the project, run by Utilities/run-benchmarks.sh,
# never part of the test suite's pass or fail.
find_package(benchmark REQUIRED)
# The JSON library the format does not use, measured against the one it does.
find_package(nlohmann_json 3 REQUIRED)
add_executable(jitter-benchmarks
  CoreBenchmarks.cxx
  EndToEndBenchmarks.cxx
  IOBenchmarks.cxx
  MachineProbe.cxx
  PipelineBenchmarks.cxx
  SyntheticRecording.cxx)
target_link_libraries(jitter-benchmarks PRIVATE
  JitterCorrection::Filters JitterCorrection::IO JitterCorrectionFormats jitter_warnings
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  benchmark::benchmark benchmark::benchmark_main nlohmann_json::nlohmann_json jitter_format_libraries)
# The end-to-end benchmark runs the tool itself, as users do.
target_compile_definitions(jitter-benchmarks PRIVATE
  JITTER_CORRECT_TOOL="$<TARGET_FILE:jitter-correct>")
add_dependencies(jitter-benchmarks jitter-correct)
add_custom_target(benchmarks DEPENDS jitter-benchmarks)

# Writes the hour-long table the memory measurement reads.
add_executable(jitter-make-recording MakeRecordingMain.cxx SyntheticRecording.cxx)
target_link_libraries(jitter-make-recording PRIVATE JitterCorrectionFormats jitter_warnings)
