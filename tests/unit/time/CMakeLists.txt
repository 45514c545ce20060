# tests for estimation/time
adcs_unit_test(time_test SOURCES calendar_test.cpp leap_mission_test.cpp iso8601_test.cpp
               LIBS adcs_est_time)
