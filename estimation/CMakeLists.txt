# Onboard models and estimators (pure logic: inputs in, outputs out; no HAL, no clock reads).
add_subdirectory(time)
add_subdirectory(frames)
add_subdirectory(sun)
add_subdirectory(sgp4)
add_subdirectory(igrf)
add_subdirectory(attitude)
add_subdirectory(sunsensor)
add_subdirectory(rate_ekf)
