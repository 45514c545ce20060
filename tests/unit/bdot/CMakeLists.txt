adcs_unit_test(bdot_test
  SOURCES
    svf_test.cpp
    outlier_test.cpp
    bdot_law_test.cpp
    bdot_faults_test.cpp
    fixed_vs_float_test.cpp
    scaling_test.cpp
    detector_test.cpp
    closed_loop_test.cpp
    fast_branch_test.cpp
  LIBS adcs_bdot)
