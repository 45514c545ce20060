// Flood acceptance test (issue E): on the udp:PORT loopback bus, a flooder sends N random
// CFP first fragments addressed to a CSP node (CanInterface + Router + Services) as fast as
// it can, and pings the node during the flood. Checks, by counting frames and timeouts:
//  * no hang: the node accounts for every frame the flooder sent (received by the node or
//    dropped by the kernel, SO_MEMINFO) and both threads finish (120 s guard);
//  * memory bounded: the node's state is fixed-size; the process RSS grows < 16 MiB;
//  * at least one ping issued during the flood is answered during the flood (all pings
//    should be; the count is printed);
//  * the pool recovers one reassembly timeout after the flood ends: after tick(t_last +
//    timeout) every slot is free, and every flood frame the reassembler saw is accounted
//    as pool_exhausted or a dropped partial packet (pool_exhausted + drops == frames).
// Usage: csp_flood_test v1|v2 [PORT]; N = 20 000 (CI) or 100 000 (ADCS_VERIFY=1).
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "can_protocol/can_interface.hpp"
#include "can_protocol/cfp.hpp"
#include "can_protocol/router.hpp"
#include "can_protocol/services.hpp"
#include "hal/host/can/can_backend.hpp"
#include "tests/support/verify.hpp"

namespace {

using namespace adcs;
using namespace adcs::csp;

constexpr std::uint16_t kNode = 4;
constexpr std::uint16_t kPinger = 10;
constexpr std::uint8_t kReplyPort = 20;
constexpr std::uint64_t kTimeout_us = kDefaultReassemblyTimeout_us;

std::uint64_t now_us() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
}

long rss_kib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmRSS:", 0) == 0) {
      return std::stol(line.substr(6));
    }
  }
  return -1;
}

class NullSystem final : public SystemControl {
 public:
  void request_reboot() override {}
  void request_shutdown() override {}
  std::uint32_t memfree_bytes() const override { return 0; }
  std::uint32_t buffers_free() const override { return kRxSlots; }
  std::size_t task_list(char*, std::size_t) const override { return 0; }
};

struct Shared {
  std::atomic<bool> flood_done{false};
  std::atomic<std::uint64_t> flooder_tx_frames{0};
  std::atomic<bool> abort{false};
};

struct NodeResult {
  IfCounters ifc{};
  RouterCounters rc{};
  hal::CanBackendStats stats{};
  std::size_t free_before_recovery = 0;
  std::size_t free_after_recovery = 0;
  bool finished = false;
};

// The CSP node: one thread, poll() on the backend fd, its own clock.
void run_node(Version v, hal::CanBackend& be, Shared& sh, NodeResult& res) {
  NullSystem sys;
  Services services(IdentInfo{"flood", "host", "v0", "", "", 0, 0}, sys);
  CanInterface iface(be, CanInterfaceConfig{v, kNode, false, kTimeout_us, {}});
  Router router(RouterConfig{v, kNode, {}, true, 10000000u}, iface.sink(), &services);
  std::uint64_t t_last_frame = now_us();
  const std::uint64_t guard = now_us() + 120000000u;
  for (;;) {
    pollfd pfd{be.fd(), POLLIN, 0};
    (void)::poll(&pfd, 1, 5);
    const std::uint64_t t = now_us();
    const std::uint64_t before = iface.counters().rx_frames;
    Packet p;
    while (iface.poll(t, p) == Status::Ok) {
      (void)router.input(p, t, iface.counters());
    }
    if (iface.counters().rx_frames != before) {
      t_last_frame = t;
    }
    iface.tick(t);
    router.tick(t);
    const hal::CanBackendStats st = be.stats();
    if (sh.flood_done.load() && st.rx_frames + st.rx_dropped >= sh.flooder_tx_frames.load()) {
      break;
    }
    if (t > guard || sh.abort.load()) {
      std::printf("node: guard expired (rx %llu + dropped %llu of %llu)\n",
                  static_cast<unsigned long long>(st.rx_frames),
                  static_cast<unsigned long long>(st.rx_dropped),
                  static_cast<unsigned long long>(sh.flooder_tx_frames.load()));
      sh.abort = true;
      return;
    }
  }
  // One reassembly timeout after the last frame of the flood, the pool must be empty.
  res.free_before_recovery = iface.free_rx_slots();
  iface.tick(t_last_frame + kTimeout_us + 1u);
  res.free_after_recovery = iface.free_rx_slots();
  res.ifc = iface.counters();
  res.rc = router.counters();
  res.stats = be.stats();
  res.finished = true;
}

hal::CanFrame random_first_fragment(Version v, std::mt19937& rng) {
  hal::CanFrame f;
  f.dlc = 8;
  const std::uint32_t r = rng();
  if (v == Version::V1) {
    const std::uint16_t len = static_cast<std::uint16_t>(3u + rng() % (kMtu - 2u));  // multi-frame
    f.id = cfp1::make_id(r & 0x1Fu, kNode, 0, static_cast<std::uint32_t>(cfp1::frame_count(len) - 1u),
                         r >> 8);
    for (auto& b : f.data) {
      b = static_cast<std::uint8_t>(rng());
    }
    f.data[4] = static_cast<std::uint8_t>(len >> 8);
    f.data[5] = static_cast<std::uint8_t>(len);
  } else {
    f.id = cfp2::make_id(r & 3u, kNode, (r >> 2) & 0x3Fu, (r >> 8) & 3u, (r >> 10) & 7u, true,
                         false);
    for (auto& b : f.data) {
      b = static_cast<std::uint8_t>(rng());
    }
  }
  return f;
}

struct PingResult {
  int sent = 0;
  int answered_during_flood = 0;
  int answered_total = 0;
};

// Flooder and pinger: one thread, one backend; the pinger is a CSP node of its own.
void run_flooder(Version v, hal::CanBackend& be, std::uint32_t n, Shared& sh, PingResult& pr) {
  CanInterface iface(be, CanInterfaceConfig{v, kPinger, false, kTimeout_us, {}});
  Router router(RouterConfig{v, kPinger, {}, false, 10000000u}, iface.sink(), nullptr);
  Socket replies;
  (void)router.bind(kReplyPort, replies);
  std::mt19937 rng(20261213u);
  const std::uint32_t ping_every = n / 10u;
  auto drain = [&](bool during) {
    Packet p;
    const std::uint64_t t = now_us();
    while (iface.poll(t, p) == Status::Ok) {
      (void)router.input(p, t, iface.counters());
    }
    while (replies.recv(p)) {
      ++pr.answered_total;
      pr.answered_during_flood += during ? 1 : 0;
    }
  };
  for (std::uint32_t i = 0; i < n && !sh.abort.load(); ++i) {
    if (ping_every > 0u && i % ping_every == ping_every / 2u) {
      Packet ping;  // single frame in both versions: 2 payload bytes
      ping.id = CspId{2, kPinger, kNode, port::kPing, kReplyPort, 0};
      ping.length = 2;
      ping.data[0] = static_cast<std::uint8_t>(pr.sent);
      ping.data[1] = 0xA5;
      if (router.sendto(ping) == Status::Ok) {
        ++pr.sent;
      }
    }
    const hal::CanFrame f = random_first_fragment(v, rng);
    while (be.send(f) == Status::Busy) {
    }
    if ((i & 63u) == 0u) {
      drain(true);
    }
  }
  drain(true);
  sh.flooder_tx_frames = be.stats().tx_frames;
  sh.flood_done = true;
  const std::uint64_t until = now_us() + 2000000u;  // late replies (not required)
  while (pr.answered_total < pr.sent && now_us() < until) {
    pollfd pfd{be.fd(), POLLIN, 0};
    (void)::poll(&pfd, 1, 10);
    drain(false);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Version v = argc > 1 && std::strcmp(argv[1], "v1") == 0 ? Version::V1 : Version::V2;
  const int port = argc > 2 ? std::atoi(argv[2]) : 21000 + static_cast<int>(::getpid() % 500) * 16;
  const std::uint32_t n = test::scaled<std::uint32_t>(20000u, 100000u);
  const std::string spec = "udp:" + std::to_string(port);
  std::string err;
  auto node_be = hal::open_can_backend(spec, err);
  auto flood_be = node_be ? hal::open_can_backend(spec, err) : nullptr;
  if (!node_be || !flood_be) {
    std::printf("cannot open %s: %s\n", spec.c_str(), err.c_str());
    return 1;
  }
  const long rss0 = rss_kib();
  Shared sh;
  NodeResult res;
  PingResult pr;
  const std::uint64_t t0 = now_us();
  std::thread node([&] { run_node(v, *node_be, sh, res); });
  std::thread flooder([&] { run_flooder(v, *flood_be, n, sh, pr); });
  flooder.join();
  node.join();
  const double secs = static_cast<double>(now_us() - t0) * 1e-6;
  const long rss1 = rss_kib();
  const char* vn = v == Version::V1 ? "v1" : "v2";
  std::printf("flood %s on %s: %u first fragments in %.2f s; node: %llu frames received, "
              "%llu dropped by the kernel; reassembler: rx_frames %u, pool_exhausted %u, "
              "drops %u, timeouts %u, frame_errors %u, rx_packets %u; router served %u\n",
              vn, spec.c_str(), n, secs, static_cast<unsigned long long>(res.stats.rx_frames),
              static_cast<unsigned long long>(res.stats.rx_dropped), res.ifc.rx_frames,
              res.ifc.pool_exhausted, res.ifc.drops, res.ifc.timeouts, res.ifc.frame_errors,
              res.ifc.rx_packets, res.rc.served);
  std::printf("pings: %d sent during the flood, %d answered during it, %d in total; "
              "free slots %zu before / %zu after tick(t_last + timeout); RSS %ld -> %ld KiB\n",
              pr.sent, pr.answered_during_flood, pr.answered_total, res.free_before_recovery,
              res.free_after_recovery, rss0, rss1);
  bool pass = res.finished;
  const bool accounted = res.finished && res.stats.rx_frames + res.stats.rx_dropped ==
                                             static_cast<std::uint64_t>(n) +
                                                 static_cast<std::uint64_t>(pr.sent);
  // Ping requests are single frames delivered as packets; everything else is flood.
  const std::uint32_t flood_seen = res.ifc.rx_frames - res.ifc.rx_packets;
  const bool balanced = res.ifc.pool_exhausted + res.ifc.drops == flood_seen &&
                        res.ifc.frame_errors == 0u && res.ifc.rx_packets == res.rc.served;
  const bool recovered = res.free_after_recovery == kRxSlots && res.ifc.timeouts > 0u;
  const bool pinged = pr.answered_during_flood >= 1;
  const bool memory = rss1 - rss0 < 16 * 1024;
  pass = pass && accounted && balanced && recovered && pinged && memory;
  std::printf("checks: finished %d, frames accounted %d, counters balanced %d, pool recovered "
              "%d, ping answered %d, memory bounded %d\n",
              res.finished, accounted, balanced, recovered, pinged, memory);
  const std::string item = std::string("E.flood.") + vn;
  test::report((item + ".ping_answered").c_str(), pr.answered_during_flood, "pings answered during flood",
               ">= 1", pinged);
  test::report((item + ".pool_recovered").c_str(), static_cast<double>(res.free_after_recovery),
               "free slots one timeout after", "== kRxSlots (4), counters balanced",
               recovered && balanced && accounted);
  test::report((item + ".rss_growth_kib").c_str(), static_cast<double>(rss1 - rss0), "KiB",
               "< 16384", memory);
  return pass ? 0 : 1;
}
