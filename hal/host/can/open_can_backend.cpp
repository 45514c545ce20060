#include <cstdlib>

#include "hal/host/can/can_backend.hpp"
#include "hal/host/can/socketcan_backend.hpp"
#include "hal/host/can/udp_bus_backend.hpp"

namespace adcs::hal {
namespace {

/// Decimal port 1..65535 or -1.
int parse_port(const std::string& s) {
  if (s.empty() || s.size() > 5) return -1;
  int v = 0;
  for (const char c : s) {
    if (c < '0' || c > '9') return -1;
    v = v * 10 + (c - '0');
  }
  return (v >= 1 && v <= 65535) ? v : -1;
}

}  // namespace

std::unique_ptr<CanBackend> open_can_backend(const std::string& spec, std::string& error) {
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string arg = (colon == std::string::npos) ? std::string() : spec.substr(colon + 1);
  if (colon != std::string::npos && kind == "socketcan") return SocketCanBackend::open(arg, error);
  if (colon != std::string::npos && kind == "udp") {
    const int port = parse_port(arg);
    if (port < 0) {
      error = "udp: '" + arg + "' is not a port number 1..65535";
      return nullptr;
    }
    return UdpBusBackend::open(port, error);
  }
  if (kind == "unix") {
    error = "unix: not provided: Unix datagram sockets queue only net.unix.max_dgram_qlen "
            "(default 10) frames per receiver; use udp:PORT (docs/VCAN.md)";
    return nullptr;
  }
  error = "unknown CAN backend spec '" + spec + "' (expected socketcan:IFACE or udp:PORT)";
  return nullptr;
}

}  // namespace adcs::hal
