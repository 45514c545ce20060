# TOML scenarios (toml++), --set overrides, dispersions for Monte Carlo (host only).
find_package(tomlplusplus REQUIRED)
add_library(adcs_sim_scenario STATIC
  toml_reader.cpp
  scenario.cpp
  dispersion.cpp
)
adcs_host_flags(adcs_sim_scenario)
target_include_directories(adcs_sim_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_sim_scenario PUBLIC adcs_sim_env adcs_sim_truth tomlplusplus::tomlplusplus)
