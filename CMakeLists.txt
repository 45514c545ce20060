# ADCS flight software — top-level build.
# Presets (CMakePresets.json): host-debug (ASan+UBSan), host-release, adcs1 (Cortex-M0), adcs2 (Cortex-M4F).
cmake_minimum_required(VERSION 3.25)
project(adcs VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ADCS_BOARD: "host" (default), "adcs1" or "adcs2"; the toolchain files set it for the targets.
set(ADCS_BOARD "host" CACHE STRING "host, adcs1 or adcs2")
set_property(CACHE ADCS_BOARD PROPERTY STRINGS host adcs1 adcs2)
option(ADCS_SANITIZE "Build host code with ASan+UBSan" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AdcsFlags)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Flight layers (compiled for host and for the boards).
add_subdirectory(common)
add_subdirectory(hal)
add_subdirectory(drivers)
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(modes)
add_subdirectory(can_protocol)
add_subdirectory(firmware)

if(ADCS_BOARD STREQUAL "host")
  enable_testing()
  add_subdirectory(host_sim)
  add_subdirectory(ground)
  add_subdirectory(tests)
  add_subdirectory(bench)
else()
  add_subdirectory(tests/target)
  add_subdirectory(bench/target)
endif()

# `adcs_flight`: every flight library (the clang -Werror build of ./adcs test builds this).
get_property(_flight GLOBAL PROPERTY ADCS_FLIGHT_TARGETS)
add_custom_target(adcs_flight DEPENDS ${_flight})
