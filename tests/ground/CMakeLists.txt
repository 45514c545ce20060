# Issue E: dictionary decoder tests, the generated-file freshness check, and the
# cross-process ground/node tests on the udp loopback bus (CSP v1 and v2).
find_package(nlohmann_json 3 REQUIRED)
adcs_unit_test(dictionary_test SOURCES dictionary_test.cpp LIBS adcs_common nlohmann_json::nlohmann_json)
# gcc 12 at -O3 reports a false -Warray-bounds inside std::vector<uint8_t>::insert (libstdc++
# memmove of a range it just grew); host-only test code, so that one warning stays a warning here.
target_compile_options(dictionary_test PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-error=array-bounds>)

adcs_unit_test(ground_cli_test SOURCES ground_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(ground_cli_test PRIVATE
  ADCS_NODE_BIN="$<TARGET_FILE:adcs_node>" ADCS_GROUND_BIN="$<TARGET_FILE:adcs_ground>"
  ADCS_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(ground_cli_test adcs_node adcs_ground)

if(EXISTS /usr/bin/python3)
  add_test(NAME dictionary.fresh
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/gen_dictionary.py --check)
endif()

# cfp_check: candump capture -> CFP decode check (shipped into the vcan VM, tests/vcan).
add_executable(cfp_check cfp_check.cpp)
adcs_host_flags(cfp_check)
target_link_libraries(cfp_check PRIVATE adcs_can_protocol)

# Issue F: forged telecommands end to end (adcs_node process + in-process ground client).
adcs_unit_test(auth_e2e_test SOURCES auth_e2e_test.cpp LIBS adcs_ground_lib adcs_tc_dispatch)
target_compile_definitions(auth_e2e_test PRIVATE ADCS_NODE_BIN="$<TARGET_FILE:adcs_node>")
add_dependencies(auth_e2e_test adcs_node)

# Issue F: the simulated EPS powering a node process (host_sim/eps).
adcs_unit_test(eps_e2e_test SOURCES eps_e2e_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(eps_e2e_test PRIVATE ADCS_NODE_BIN="$<TARGET_FILE:adcs_node>"
  ADCS_GROUND_BIN="$<TARGET_FILE:adcs_ground>" ADCS_EPS_BIN="$<TARGET_FILE:adcs_eps>")
add_dependencies(eps_e2e_test adcs_node adcs_ground adcs_eps)

# Issue F deliverable 6: ring log and SAMPLE capture downloaded and plotted by the ground tool.
adcs_unit_test(log_e2e_test SOURCES log_e2e_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(log_e2e_test PRIVATE ADCS_NODE_BIN="$<TARGET_FILE:adcs_node>"
  ADCS_GROUND_BIN="$<TARGET_FILE:adcs_ground>")
add_dependencies(log_e2e_test adcs_node adcs_ground)

# Issue F: the simulator's boards on the bus (./adcs sim --bus), commanded by adcs_ground.
adcs_unit_test(sim_bus_e2e_test SOURCES sim_bus_e2e_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(sim_bus_e2e_test PRIVATE ADCS_SIM_BIN="$<TARGET_FILE:adcs_sim>"
  ADCS_GROUND_BIN="$<TARGET_FILE:adcs_ground>")
add_dependencies(sim_bus_e2e_test adcs_sim adcs_ground)
