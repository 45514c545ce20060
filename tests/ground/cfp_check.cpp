// cfp_check: decode a `candump -L` capture as CFP v1 / CFP2 and check it (runs inside the
// vcan VM, tests/vcan/vm_ground.sh, and on the host). Every frame must be an extended frame
// between the expected CSP addresses, every frame must belong to a complete packet
// (can_protocol's reassembler: no frame errors, drops, overflows), and at least MIN packets
// must decode with a CSP header whose service port is one of the expected ports.
//   cfp_check VERSION MIN_PACKETS ADDR_A ADDR_B PORT[,PORT...] < capture.log
// Prints one line per packet and a summary; exit 0 if the capture is valid, 1 otherwise.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include "can_protocol/cfp.hpp"
#include "can_protocol/reassembler.hpp"

using namespace adcs;

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: cfp_check 1|2 MIN_PACKETS ADDR_A ADDR_B PORT[,PORT...] < candump-L.log\n");
    return 2;
  }
  const int ver = std::atoi(argv[1]);
  const long min_packets = std::atol(argv[2]);
  const std::set<unsigned> addrs{static_cast<unsigned>(std::atoi(argv[3])), static_cast<unsigned>(std::atoi(argv[4]))};
  std::set<unsigned> ports;
  std::stringstream ps(argv[5]);
  for (std::string p; std::getline(ps, p, ',');) {
    ports.insert(static_cast<unsigned>(std::atoi(p.c_str())));
  }
  const csp::Version v = ver == 1 ? csp::Version::V1 : csp::Version::V2;
  csp::IfCounters c{};
  csp::Reassembler<8> rx(v, c);
  long frames = 0, packets = 0, bad = 0;
  std::string line;
  while (std::getline(std::cin, line)) {
    // "(1700000000.123456) vcan0 0A2806A5#9450680100 0A0001"
    double ts = 0;
    char iface[32], frame[64];
    if (std::sscanf(line.c_str(), "(%lf) %31s %63s", &ts, iface, frame) != 3) {
      continue;
    }
    const char* hash = std::strchr(frame, '#');
    if (hash == nullptr || hash - frame != 8) {
      std::printf("BAD not an extended frame: %s\n", frame);
      ++bad;
      continue;
    }
    hal::CanFrame f;
    f.id = static_cast<std::uint32_t>(std::strtoul(std::string(frame, 8).c_str(), nullptr, 16));
    const std::string data = hash + 1;
    f.dlc = static_cast<std::uint8_t>(data.size() / 2);
    for (std::size_t k = 0; k < f.dlc && k < 8; ++k) {
      f.data[k] = static_cast<std::uint8_t>(std::strtoul(data.substr(2 * k, 2).c_str(), nullptr, 16));
    }
    ++frames;
    const unsigned a = ver == 1 ? csp::cfp1::src(f.id) : csp::cfp2::sender(f.id);
    const unsigned b = ver == 1 ? csp::cfp1::dst(f.id) : csp::cfp2::dst(f.id);
    if (addrs.count(a) == 0 || addrs.count(b) == 0 || a == b) {
      std::printf("BAD frame %08X: addresses %u -> %u not between the expected nodes\n", f.id, a, b);
      ++bad;
      continue;
    }
    csp::Packet p;
    if (rx.push(f, static_cast<std::uint64_t>(ts * 1e6), p) == Status::Ok) {
      ++packets;
      const bool port_ok = ports.count(p.id.dport) != 0 || ports.count(p.id.sport) != 0;
      std::printf("%s packet %u:%u -> %u:%u len %u\n", port_ok ? "ok " : "BAD", p.id.src, p.id.sport, p.id.dst,
                  p.id.dport, p.length);
      bad += port_ok ? 0 : 1;
    }
  }
  const bool ok = bad == 0 && c.frame_errors == 0 && c.drops == 0 && c.overflows == 0 && packets >= min_packets &&
                  rx.free_slots() == 8;
  std::printf("cfp_check: CSP v%d frames %ld packets %ld bad %ld frame_errors %u drops %u overflows %u incomplete %zu -> %s\n",
              ver, frames, packets, bad, c.frame_errors, c.drops, c.overflows, 8 - rx.free_slots(),
              ok ? "VALID" : "INVALID");
  return ok ? 0 : 1;
}
