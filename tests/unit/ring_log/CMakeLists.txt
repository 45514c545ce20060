# Ring log in external flash + SAMPLE capture (modes/ring_log.hpp, modes/sample_capture.hpp)
# on the host NOR flash model (host_sim/devices/sim_flash.hpp).
adcs_unit_test(ring_log_test SOURCES ring_log_test.cpp sample_capture_test.cpp LIBS adcs_ring_log adcs_sim_devices)
