# libFuzzer harnesses (issue E deliverable 7). Built only in the clang fuzz tree that
# scripts/fuzz.sh configures (build/fuzz, -DADCS_FUZZ=ON); nothing happens otherwise.
option(ADCS_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
if(NOT ADCS_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ADCS_FUZZ needs clang (libFuzzer): configure with scripts/fuzz.sh")
endif()

set(ADCS_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# Coverage feedback from the code under test, not only from the harness.
target_compile_options(adcs_can_protocol PRIVATE -fsanitize=fuzzer-no-link ${ADCS_FUZZ_SAN})

function(adcs_fuzz_target name)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${ARGN})
  adcs_host_flags(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${ADCS_FUZZ_SAN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${ADCS_FUZZ_SAN})
  target_link_libraries(fuzz_${name} PRIVATE adcs_can_protocol)
endfunction()

adcs_fuzz_target(cfp_reassembly)
adcs_fuzz_target(csp_header)
adcs_fuzz_target(decoders fuzz_dictionary_slot.cpp)

add_executable(fuzz_gen_seeds gen_seeds.cpp)
adcs_host_flags(fuzz_gen_seeds)
target_link_libraries(fuzz_gen_seeds PRIVATE adcs_can_protocol)
add_custom_target(adcs_fuzz_all DEPENDS fuzz_cfp_reassembly fuzz_csp_header fuzz_decoders
                                        fuzz_gen_seeds)
