# adcs_sim (one scenario run) and adcs_montecarlo (campaigns, shards, merge). Host tools.
find_package(CLI11 CONFIG REQUIRED)
add_library(adcs_sim_app STATIC sim_common.cpp montecarlo.cpp)
adcs_host_flags(adcs_sim_app)
target_compile_definitions(adcs_sim_app PRIVATE ADCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(adcs_sim_app PUBLIC adcs_sim_runner)

add_executable(adcs_sim adcs_sim.cpp)
adcs_host_flags(adcs_sim)
target_link_libraries(adcs_sim PRIVATE adcs_sim_app CLI11::CLI11)

add_executable(adcs_montecarlo adcs_montecarlo.cpp)
adcs_host_flags(adcs_sim_app)
adcs_host_flags(adcs_montecarlo)
target_link_libraries(adcs_montecarlo PRIVATE adcs_sim_app CLI11::CLI11 Threads::Threads)
find_package(Threads REQUIRED)
