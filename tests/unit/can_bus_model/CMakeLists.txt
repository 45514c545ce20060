adcs_unit_test(can_bus_model_test
  SOURCES frame_bits_test.cpp sim_bus_test.cpp csp_over_sim_bus_test.cpp
  LIBS adcs_sim_can_bus adcs_can_protocol)
