# JITTER_SANITIZE=address,undefined (or any -fsanitize= list) instruments the whole build,
# third-party code excluded: a second build tree runs the test suite under the sanitizers.
set(JITTER_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for a sanitizer build")
if (JITTER_SANITIZE)
  add_compile_options(-fsanitize=${JITTER_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${JITTER_SANITIZE})
endif ()
