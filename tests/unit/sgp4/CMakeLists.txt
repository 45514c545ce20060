# SGP4 + TLE tests: Vallado's verification set (data/sgp4), parser errors, epoch, oracle.
adcs_unit_test(sgp4_test
  SOURCES tle_parse_test.cpp tle_epoch_test.cpp sgp4_verification_test.cpp
          sgp4_oracle_test.cpp verification_reader.cpp
  LIBS adcs_est_sgp4)
