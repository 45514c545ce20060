# Truth model of the host simulator (host only, double precision): spacecraft configuration,
# rigid-body dynamics with an SO(3) integrator, environmental disturbance torques.
add_library(adcs_sim_truth STATIC
  spacecraft_config.cpp
  rigid_body.cpp
  disturbances.cpp
  verification.cpp
)
adcs_host_flags(adcs_sim_truth)
target_include_directories(adcs_sim_truth PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_sim_truth PUBLIC adcs_common Eigen3::Eigen)
# The truth model is the simulator's inner loop: optimise it in Debug too (the sanitisers stay
# on), otherwise a debug+ASan scenario runs slower than real time.
target_compile_options(adcs_sim_truth PRIVATE $<$<CONFIG:Debug>:-O2>)
