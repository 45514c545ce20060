adcs_unit_test(rate_ekf_test
  SOURCES
    rate_model_test.cpp
    rate_ekf_test.cpp
  LIBS adcs_est_rate_ekf adcs_est_igrf adcs_sim_truth adcs_sim_devices)
target_compile_options(rate_ekf_test PRIVATE $<$<CONFIG:Debug>:-O1>)
