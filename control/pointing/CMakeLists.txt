# control/pointing: pointing references (nadir/orbit frame, ground station, Sun, inertial
# hold) and the magnetorquer-only pointing controller with its rate guard (issue H).
# See README.md and docs/POINTING.md.
adcs_flight_library(adcs_pointing
  nadir.cpp
  ground_station.cpp
  sun_pointing.cpp
  controller.cpp
  lqr.cpp
  rate_guard.cpp
  slew.cpp)
target_link_libraries(adcs_pointing PUBLIC adcs_est_frames adcs_common)
