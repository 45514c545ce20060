# adcs_model: ./adcs model — command-line access to the onboard environment models (host tool,
# CLI11 + nlohmann-json, both Debian header-only packages). See adcs_model.cpp.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(adcs_model
  adcs_model.cpp
  cli_common.cpp
  cmd_sgp4.cpp
  cmd_igrf.cpp
  igrf_dispatch.cpp
  cmd_sun.cpp)
adcs_host_flags(adcs_model)
target_link_libraries(adcs_model PRIVATE adcs_est_sgp4 adcs_est_igrf adcs_est_sun adcs_est_time
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
