# Simulated EPS (host_sim/eps): ADCS_ON / ADCS_OFF / ADCS_SET_DEFAULT (Table H.1).
adcs_unit_test(eps_core_test SOURCES eps_core_test.cpp LIBS adcs_eps_core adcs_tc_dispatch)
