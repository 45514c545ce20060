# Environment of the truth model (host only): orbit (SGP4 or two-body + J2), IGRF-14 degree 13,
# Sun and conical eclipse, uniform-reflectivity Earth albedo, exponential atmosphere.
add_library(adcs_sim_env STATIC
  orbit.cpp
  albedo.cpp
  environment_model.cpp
)
adcs_host_flags(adcs_sim_env)
target_include_directories(adcs_sim_env PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_sim_env PUBLIC adcs_sim_truth adcs_est_sgp4 adcs_est_igrf adcs_est_sun
                      adcs_est_frames adcs_est_time adcs_common Eigen3::Eigen)
target_compile_options(adcs_sim_env PRIVATE $<$<CONFIG:Debug>:-O2>)
