# tests for estimation/sun
adcs_unit_test(sun_test SOURCES sun_test.cpp eclipse_test.cpp
               LIBS adcs_est_sun adcs_est_frames adcs_est_time)
