# tests for estimation/frames
adcs_unit_test(frames_test SOURCES frames_erfa_test.cpp geodetic_test.cpp orbit_ned_test.cpp
               LIBS adcs_est_frames adcs_est_time)
