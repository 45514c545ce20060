# Telecommand dispatcher (modes/tc_dispatch.*): Table H.1 matrix, guards, authentication.
adcs_unit_test(tc_dispatch_test
  SOURCES tc_matrix_test.cpp tc_dispatch_test.cpp
  LIBS adcs_tc_dispatch)
