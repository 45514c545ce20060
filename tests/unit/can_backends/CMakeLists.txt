adcs_unit_test(can_backends_test
  SOURCES socketcan_frame_test.cpp udp_wire_test.cpp udp_bus_test.cpp udp_bus_fork_test.cpp
          socketcan_test.cpp factory_test.cpp
  LIBS adcs_can_host)
