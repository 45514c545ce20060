# Onboard sun-vector algorithms (float, ADCS2): photodiodes, solar cells, tilted cells
# (Grubin), panel I–V sun angle, onboard Earth-albedo compensation. See docs/SUNSENSOR_RATE.md.
adcs_flight_library(adcs_est_sunsensor
  current_cal.cpp
  six_face_sun.cpp
  tilted_cell_sun.cpp
  panel_angle.cpp
  albedo_onboard.cpp
  albedo_pipeline.cpp)
target_link_libraries(adcs_est_sunsensor PUBLIC adcs_common)
