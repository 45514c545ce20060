# Bare CSP node on the host (issue E deliverable 5): ./adcs node. The node core is flight
# code (the same wiring goes into firmware/); main and the backend glue are host code.
adcs_flight_library(adcs_node_core node_core.cpp node_services.cpp node_target.cpp node_log.cpp)
target_link_libraries(adcs_node_core PUBLIC adcs_can_protocol adcs_fw_common adcs_tc_dispatch adcs_est_sgp4 adcs_ring_log)

find_package(CLI11 CONFIG REQUIRED)
add_executable(adcs_node node_main.cpp)
adcs_host_flags(adcs_node)
target_link_libraries(adcs_node PRIVATE adcs_node_core adcs_fw_adcs1 adcs_fw_adcs2 adcs_can_host
                      adcs_hal_host adcs_board_halt adcs_sim_devices CLI11::CLI11)
target_compile_definitions(adcs_node PRIVATE
  ADCS_FW_VERSION_STR="${PROJECT_VERSION}"
  ADCS_FW_VERSION_NUM=${PROJECT_VERSION_MAJOR}*65536+${PROJECT_VERSION_MINOR}*256+${PROJECT_VERSION_PATCH})
