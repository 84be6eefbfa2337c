# One interface target carries the project's warning flags, so every target of ours opts in
# with a single PRIVATE link and third-party headers are not affected.
add_library(jitter_warnings INTERFACE)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(jitter_warnings INTERFACE -Wall -Wextra -Wshadow)
  option(JITTER_WARNINGS_AS_ERRORS "Treat the project's compiler warnings as errors" OFF)
  if (JITTER_WARNINGS_AS_ERRORS)
    target_compile_options(jitter_warnings INTERFACE -Werror)
  endif ()
endif ()
