# Compiler flags shared by every target.
#
# adcs_flight_library(NAME SOURCES...) declares a library of flight code: it is built with
# the flight rules (no exceptions, no RTTI, no Eigen heap) on host and target alike, and
# with warnings as errors. Host-only code (host_sim, ground, tests) uses adcs_host_flags().

set(ADCS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wcast-align -Wnull-dereference
                  -Wimplicit-fallthrough -Wundef -Werror)
set(ADCS_FLIGHT_FLAGS -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wdouble-promotion)
set(ADCS_FLIGHT_DEFS EIGEN_NO_MALLOC)
# On the boards Eigen's asserts would pull in newlib's fprintf (and malloc): our own asserts stay.
if(NOT ADCS_BOARD STREQUAL "host")
  list(APPEND ADCS_FLIGHT_DEFS EIGEN_NO_DEBUG)
endif()

if(ADCS_BOARD STREQUAL "host")
  add_compile_definitions(ADCS_HOST=1)
  if(ADCS_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
  endif()
else()
  add_compile_definitions(ADCS_TARGET=1)
  if(ADCS_BOARD STREQUAL "adcs1")
    add_compile_definitions(ADCS_BOARD_ADCS1=1)
  else()
    add_compile_definitions(ADCS_BOARD_ADCS2=1)
  endif()
endif()

function(adcs_flight_flags tgt)
  target_compile_options(${tgt} PRIVATE ${ADCS_WARNINGS} $<$<COMPILE_LANGUAGE:CXX>:${ADCS_FLIGHT_FLAGS}>)
  target_compile_definitions(${tgt} PUBLIC ${ADCS_FLIGHT_DEFS})
  target_include_directories(${tgt} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${tgt} PUBLIC Eigen3::Eigen)
endfunction()

function(adcs_flight_library name)
  add_library(${name} STATIC ${ARGN})
  adcs_flight_flags(${name})
  set_property(GLOBAL APPEND PROPERTY ADCS_FLIGHT_TARGETS ${name})
endfunction()

# Header-only flight library.
function(adcs_flight_interface name)
  add_library(${name} INTERFACE)
  target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} INTERFACE ${ADCS_FLIGHT_DEFS})
  target_link_libraries(${name} INTERFACE Eigen3::Eigen)
endfunction()

function(adcs_host_flags tgt)
  target_compile_options(${tgt} PRIVATE ${ADCS_WARNINGS})
  target_include_directories(${tgt} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()
