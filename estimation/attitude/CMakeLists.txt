# Attitude determination: Wahba (SVD) with covariance, TRIAD, quaternion UKF (6 and 12 error
# states). Pure logic; see docs/ATTITUDE.md.
adcs_flight_library(adcs_est_attitude
  wahba.cpp
  triad.cpp
  attitude_ukf.cpp
  mag_alignment.cpp
  residual_dipole.cpp)
# small_cholesky.hpp: plain-loop Cholesky (Eigen LLT::solve keeps a malloc fallback)
target_link_libraries(adcs_est_attitude PUBLIC adcs_common)
