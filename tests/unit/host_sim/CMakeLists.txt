# tests for host_sim (truth model)
adcs_unit_test(host_sim_test
  SOURCES config_test.cpp rigid_body_test.cpp disturbances_test.cpp conservation_test.cpp
          seed_e4_test.cpp
  LIBS adcs_sim_truth)
