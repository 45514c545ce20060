adcs_unit_test(common_test
  SOURCES quaternion_test.cpp fixed_test.cpp containers_test.cpp assert_test.cpp
  LIBS adcs_common)
