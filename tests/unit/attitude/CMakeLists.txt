# tests for estimation/attitude (truth: host_sim/truth rigid-body propagation)
adcs_unit_test(attitude_point_test SOURCES wahba_test.cpp triad_test.cpp
               LIBS adcs_est_attitude)
