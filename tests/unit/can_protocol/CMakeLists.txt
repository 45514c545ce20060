adcs_unit_test(can_protocol_test
  SOURCES header_test.cpp crc32c_test.cpp cfp_layout_test.cpp reassembly_test.cpp hmac_test.cpp router_test.cpp bus_test.cpp cfp_vectors_test.cpp flood_regression_test.cpp
  LIBS adcs_can_protocol)
