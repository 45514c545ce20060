# Static analysis of the flight folders as ctest tests (zero findings).
add_test(NAME lint.clang-tidy COMMAND ${PROJECT_SOURCE_DIR}/scripts/lint.sh clang-tidy ${CMAKE_BINARY_DIR})
add_test(NAME lint.cppcheck COMMAND ${PROJECT_SOURCE_DIR}/scripts/lint.sh cppcheck ${CMAKE_BINARY_DIR})
set_tests_properties(lint.clang-tidy lint.cppcheck PROPERTIES TIMEOUT 1500 LABELS lint)
