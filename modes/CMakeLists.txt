# modes/: mode machine (seed 001 §3.6), parameter store (App. H.2), FDI/supervisor (§6.7),
# telecommand authentication. Pure logic; integer only in the parts ADCS1 uses. docs/MODES.md.
adcs_flight_library(adcs_modes
  mode_machine.cpp
  crc32.cpp
  param_store.cpp
  adcs_params.cpp
  sha256.cpp
  tc_auth.cpp
  fdi.cpp
)
target_link_libraries(adcs_modes PUBLIC adcs_common)

# Telecommand dispatcher (Table H.1 over the dictionary, authentication, state checks).
adcs_flight_library(adcs_tc_dispatch tc_dispatch.cpp tc_config.cpp)
target_link_libraries(adcs_tc_dispatch PUBLIC adcs_modes)

# One-orbit ring log in external flash and the SAMPLE capture buffer (issue F deliverable 6).
adcs_flight_library(adcs_ring_log ring_log.cpp)
target_link_libraries(adcs_ring_log PUBLIC adcs_modes adcs_hal)
