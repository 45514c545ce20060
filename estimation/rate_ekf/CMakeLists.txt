# Gyro-less angular-rate EKF on sequential vector measurements (seed 000 §5.1, §5.3), float,
# ADCS2 only (ADCS1 stays float-free). See docs/SUNSENSOR_RATE.md.
adcs_flight_library(adcs_est_rate_ekf
  rate_ekf.cpp
  rate_model.cpp
  rate_tracking_ekf.cpp)
target_link_libraries(adcs_est_rate_ekf PUBLIC adcs_common)
