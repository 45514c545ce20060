# Scenario tests of the simulator programs (adcs_sim, adcs_montecarlo): uncontrolled run,
# determinism, Monte Carlo shards vs unsharded, scenario error messages, speed (VERIFY row).
# Reduced sizes in CI; full size (10 orbits, 20 Monte Carlo runs) under ADCS_VERIFY=1.
find_package(nlohmann_json 3 REQUIRED)
adcs_unit_test(sim_scenario_test SOURCES sim_scenario_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(sim_scenario_test adcs_sim adcs_montecarlo)
target_compile_definitions(sim_scenario_test PRIVATE
  ADCS_SIM_BIN="$<TARGET_FILE:adcs_sim>" ADCS_MC_BIN="$<TARGET_FILE:adcs_montecarlo>")
target_include_directories(sim_scenario_test PRIVATE ${PROJECT_SOURCE_DIR})
adcs_unit_test(detumble_test SOURCES detumble_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(detumble_test adcs_sim)
target_compile_definitions(detumble_test PRIVATE ADCS_SIM_BIN="$<TARGET_FILE:adcs_sim>")
target_include_directories(detumble_test PRIVATE ${PROJECT_SOURCE_DIR})
adcs_unit_test(sim_env_test SOURCES sim_env_test.cpp LIBS adcs_sim_env)
adcs_unit_test(sim_config_test SOURCES sim_config_test.cpp LIBS adcs_sim_scenario)
# Issue F: cold boot / resets / faults through the runner in-process (tests/sim/sim_boot_test.cpp).
adcs_unit_test(sim_boot_test SOURCES sim_boot_test.cpp LIBS adcs_sim_runner)
target_include_directories(sim_boot_test PRIVATE ${PROJECT_SOURCE_DIR})
# Issue G: attitude estimation on ADCS2 through the runner in-process (estimation.toml).
adcs_unit_test(sim_estimation_test SOURCES sim_estimation_test.cpp LIBS adcs_sim_runner)
target_include_directories(sim_estimation_test PRIVATE ${PROJECT_SOURCE_DIR})
# Issue F: coil FDI on ADCS1 (open / shorted coil during detumbling) through the runner.
adcs_unit_test(sim_fdi_test SOURCES sim_fdi_test.cpp LIBS adcs_sim_runner)
target_include_directories(sim_fdi_test PRIVATE ${PROJECT_SOURCE_DIR})
# Issue H: pointing on ADCS2 with the estimator in the loop through the runner in-process.
adcs_unit_test(pointing_sim_test SOURCES pointing_test.cpp LIBS adcs_sim_runner)
target_include_directories(pointing_sim_test PRIVATE ${PROJECT_SOURCE_DIR})
