# control/bdot: B-dot detumble controller, state-variable filter, outlier filter, detumble-done
# detection and output scaling. Header templates; explicit instantiations per scalar family
# in separate objects so the ADCS1 image links only bdot_fixed.cpp.o (a static library pulls
# only the objects that are referenced).
adcs_flight_library(adcs_bdot
  bdot_float.cpp
  bdot_fixed.cpp
)
target_link_libraries(adcs_bdot PUBLIC adcs_common)
