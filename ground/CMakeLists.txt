# adcs_ground (./adcs ground): host-only ground tool, CLI11 + nlohmann-json. See README.md.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Magnetometer hard/soft-iron fit (issue G): host library of its own, tested in tests/unit/attitude.
add_library(adcs_mag_calibration STATIC mag_calibration.cpp)
adcs_host_flags(adcs_mag_calibration)
target_include_directories(adcs_mag_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_mag_calibration PUBLIC adcs_common)
add_library(adcs_ground_lib STATIC client.cpp dict_lookup.cpp session.cpp verbs_basic.cpp
            verbs_dict.cpp verbs_data.cpp verbs_keys.cpp verbs_log.cpp mag_calibration_verb.cpp)
adcs_host_flags(adcs_ground_lib)
target_include_directories(adcs_ground_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_ground_lib PUBLIC adcs_can_protocol adcs_can_host adcs_tc_dispatch adcs_mag_calibration nlohmann_json::nlohmann_json)
target_compile_definitions(adcs_ground_lib PRIVATE ADCS_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_dump.py")

add_executable(adcs_ground ground_main.cpp)
adcs_host_flags(adcs_ground)
target_link_libraries(adcs_ground PRIVATE adcs_ground_lib CLI11::CLI11)
