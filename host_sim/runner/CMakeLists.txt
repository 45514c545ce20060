# Lockstep runner: physics (truth + environment) and the firmware nodes on a simulated clock;
# CSV log, summary.json (host only).
find_package(nlohmann_json 3 REQUIRED)
add_library(adcs_sim_runner STATIC
  firmware_node.cpp
  fault_injector.cpp
  mode_metrics.cpp
  detumble_metrics.cpp
  attitude_metrics.cpp
  pointing_metrics.cpp
  command_schedule.cpp
  csv_log.cpp
  runner.cpp
  bus_node.cpp
)
adcs_host_flags(adcs_sim_runner)
target_include_directories(adcs_sim_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_sim_runner PUBLIC adcs_sim_scenario adcs_sim_env adcs_sim_truth
                      adcs_sim_devices adcs_fw_adcs1 adcs_fw_adcs2 adcs_node_core adcs_can_host
                      nlohmann_json::nlohmann_json)
# ./adcs sim --bus: the boards' CSP ident (as adcs_node's)
set_source_files_properties(bus_node.cpp PROPERTIES COMPILE_DEFINITIONS
  "ADCS_FW_VERSION_STR=\"${PROJECT_VERSION}\";ADCS_FW_VERSION_NUM=${PROJECT_VERSION_MAJOR}*65536+${PROJECT_VERSION_MINOR}*256+${PROJECT_VERSION_PATCH}")
target_compile_options(adcs_sim_runner PRIVATE $<$<CONFIG:Debug>:-O2>)
