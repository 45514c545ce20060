# tests for estimation/attitude (truth: host_sim/truth rigid-body propagation)
adcs_unit_test(attitude_point_test SOURCES wahba_test.cpp triad_test.cpp mag_alignment_test.cpp
               LIBS adcs_est_attitude)
adcs_unit_test(attitude_ukf_test SOURCES ukf_numerics_test.cpp ukf_convergence_test.cpp ukf_tuned_test.cpp
               LIBS adcs_est_attitude adcs_sim_truth)
adcs_unit_test(estimation_task_test SOURCES estimation_task_test.cpp LIBS adcs_fw_adcs2)
adcs_unit_test(mag_calibration_test SOURCES mag_calibration_test.cpp LIBS adcs_mag_calibration)
adcs_unit_test(residual_dipole_test SOURCES residual_dipole_test.cpp LIBS adcs_est_attitude)
