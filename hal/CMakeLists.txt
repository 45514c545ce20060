# HAL interfaces (header-only) plus the platform implementations chosen by the build:
# hal/host for the host build, hal/cortexm for the two boards. Logic never #ifdefs on platform.
adcs_flight_library(adcs_hal console.cpp)
target_link_libraries(adcs_hal PUBLIC adcs_common)

if(ADCS_BOARD STREQUAL "host")
  add_subdirectory(host)
else()
  add_subdirectory(cortexm)
endif()
