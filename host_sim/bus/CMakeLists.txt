# Simulated in-process CAN bus with bit timing (host only): docs/CSP.md "Simulated CAN bus".
add_library(adcs_sim_can_bus STATIC can_bit_timing.cpp sim_can_bus.cpp)
adcs_host_flags(adcs_sim_can_bus)
target_include_directories(adcs_sim_can_bus PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_sim_can_bus PUBLIC adcs_hal)
