# Host CAN backends behind hal::CanController: SocketCAN and the udp:PORT loopback bus,
# opened by spec string with open_can_backend() (docs/VCAN.md).
add_library(adcs_can_host STATIC
  socketcan_frame.cpp socketcan_backend.cpp
  udp_bus_wire.cpp udp_bus_slots.cpp udp_bus_backend.cpp
  socket_util.cpp open_can_backend.cpp)
adcs_host_flags(adcs_can_host)
target_include_directories(adcs_can_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_can_host PUBLIC adcs_hal)
