# CSP node of a board application (issue E deliverable 5, issue F): ./adcs node and ./adcs sim
# --bus. The node core is flight code (the same wiring goes into firmware/); main and the
# simulator attachment (host_sim/runner/bus_node) are host code.
adcs_flight_library(adcs_node_core node_core.cpp node_services.cpp node_log.cpp app_node.cpp)
target_link_libraries(adcs_node_core PUBLIC adcs_can_protocol adcs_fw_tc_target adcs_ring_log)

find_package(CLI11 CONFIG REQUIRED)
add_executable(adcs_node node_main.cpp)
adcs_host_flags(adcs_node)
target_link_libraries(adcs_node PRIVATE adcs_sim_runner adcs_node_core adcs_can_host
                      adcs_hal_host adcs_board_halt CLI11::CLI11)
