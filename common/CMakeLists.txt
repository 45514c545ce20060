# Core library of flight code: conventions (quaternions, DCM, Euler), status/result,
# assert routing, fixed-point Q-format, fixed-capacity containers. Depends on nothing but Eigen.
adcs_flight_library(adcs_common
  core/assert.cpp
  fixed/q_format.cpp
)
# board_halt() comes from the platform: hal/host or hal/cortexm define adcs_board_halt.
target_link_libraries(adcs_common PUBLIC adcs_board_halt)
