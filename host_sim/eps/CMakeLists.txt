# Simulated EPS (issue F deliverable 7): ADCS_ON / ADCS_OFF / ADCS_SET_DEFAULT over the bus.
add_library(adcs_eps_core STATIC eps_core.cpp)
adcs_host_flags(adcs_eps_core)
target_include_directories(adcs_eps_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_eps_core PUBLIC adcs_modes)

find_package(CLI11 CONFIG REQUIRED)
add_executable(adcs_eps eps_main.cpp)
adcs_host_flags(adcs_eps)
target_link_libraries(adcs_eps PRIVATE adcs_eps_core adcs_can_protocol adcs_can_host adcs_hal_host adcs_board_halt CLI11::CLI11)
