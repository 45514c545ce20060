# CSP v1/v2 over CAN (CFP v1 / CFP2), byte-compatible with libcsp. Flight code: see README.md.
adcs_flight_library(adcs_can_protocol
  csp_header.cpp
  crc32c.cpp
  cfp_encode.cpp
  reassembler.cpp
  sha1.cpp
  hmac.cpp
  security.cpp
  bus_monitor.cpp
  can_interface.cpp
  services.cpp
  router.cpp
)
target_link_libraries(adcs_can_protocol PUBLIC adcs_common adcs_hal)
