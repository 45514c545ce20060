# Time: calendar <-> split Julian date, leap seconds, UTC -> TAI -> TT, GMST (IAU-82),
# mission time, ISO-8601 parsing. See README.md.
adcs_flight_library(adcs_est_time
  calendar.cpp
  leap_seconds.cpp
  time_scales.cpp
  gmst.cpp
  mission_time.cpp
  iso8601.cpp)
target_link_libraries(adcs_est_time PUBLIC adcs_common)
