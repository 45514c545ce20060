# Frames: TEME (N, the project's inertial frame) <-> J2000 / mean of date, ECEF via GMST,
# WGS-84 geodetic/geocentric, NED, orbit frame O. See README.md and docs/FRAMES.md.
adcs_flight_library(adcs_est_frames
  precession_nutation.cpp
  frames_instantiate.cpp)
target_link_libraries(adcs_est_frames PUBLIC adcs_est_time adcs_common)
