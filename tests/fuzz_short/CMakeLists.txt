# Short fuzz run in the normal (gcc) host trees: scripts/fuzz.sh --short configures its own
# clang tree build/fuzz and runs each harness 2e5 executions or 20 s. Skipped (exit 77)
# when clang is missing. The full 1e7-execution run is `./adcs fuzz`.
if(ADCS_FUZZ)
  return()  # inside the fuzz tree itself
endif()
add_test(NAME fuzz.short COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --short)
set_tests_properties(fuzz.short PROPERTIES TIMEOUT 1200 SKIP_RETURN_CODE 77 LABELS fuzz)
