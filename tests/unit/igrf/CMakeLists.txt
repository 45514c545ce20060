# tests for estimation/igrf (docs/IGRF.md)
adcs_unit_test(igrf_test
  SOURCES igrf_bgs_test.cpp igrf_domain_test.cpp igrf_float_test.cpp igrf_table_test.cpp
          igrf_truncation_test.cpp
  LIBS adcs_est_igrf adcs_est_frames)

# The checked-in generated coefficient header must equal what the generator makes from
# data/igrf/IGRF14.SHC.
if(EXISTS /usr/bin/python3)
  add_test(NAME igrf_coeffs_fresh
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/gen_igrf_coeffs.py --check)
endif()
