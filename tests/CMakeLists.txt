# Host tests (GoogleTest, run by ctest; under ASan+UBSan in the host-debug preset).
find_package(GTest REQUIRED)
include(GoogleTest)

# adcs_unit_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [DATA_DIR])
# Each test binary gets ADCS_SOURCE_DIR defined so it can find data files in the tree.
function(adcs_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  adcs_host_flags(${name})
  target_compile_definitions(${name} PRIVATE ADCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(unit)
add_subdirectory(qemu)
add_subdirectory(lint)
add_subdirectory(cli)
add_subdirectory(vcan)
add_subdirectory(fuzz)
add_subdirectory(fuzz_short)
add_subdirectory(flood)
add_subdirectory(sim)
