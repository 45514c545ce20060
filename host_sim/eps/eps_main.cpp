// adcs_eps (./adcs eps): the simulated EPS as a CSP node (address 2, dictionary node "eps") on
// a CAN backend. Its power outputs start and kill the board processes given with --adcs1 /
// --adcs2 (shell commands, e.g. "adcs_node --board adcs1 --bus udp:47000 --eeprom a1.eeprom"):
// ADCS_ON starts one, ADCS_OFF kills it with SIGKILL (a power cut: nothing is saved), a board
// that exits by itself while powered (reboot) is started again, like an MCU reset. At start
// the default board (EPS EEPROM, ADCS_SET_DEFAULT) is switched on. Prints one
// "adcs_eps: ready ..." line; SIGINT/SIGTERM: boards off, exit 0. Exit 2: usage/bus/key error.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "can_protocol/can_interface.hpp"
#include "can_protocol/router.hpp"
#include "can_protocol/services.hpp"
#include "ground/key_file.hpp"
#include "hal/host/can/can_backend.hpp"
#include "hal/host/file_nvm.hpp"
#include "hal/host/host_clock.hpp"
#include "host_sim/eps/eps_core.hpp"
#include "modes/tc_dispatch.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int /*sig*/) { g_stop = 1; }

/// RAM EEPROM (erased 0xFF) when no --eeprom file is given.
class RamNvm final : public adcs::hal::Nvm {
 public:
  RamNvm() { std::memset(mem_, 0xFF, sizeof mem_); }
  std::size_t page_size() const override { return 64; }
  std::size_t page_count() const override { return 64; }
  adcs::Status read(std::size_t off, std::uint8_t* d, std::size_t n) override {
    if (off + n > sizeof mem_) return adcs::Status::OutOfRange;
    std::memcpy(d, mem_ + off, n);
    return adcs::Status::Ok;
  }
  adcs::Status write_page(std::size_t off, const std::uint8_t* d, std::size_t n) override {
    if (off + n > sizeof mem_ || n == 0 || off / 64 != (off + n - 1) / 64) return adcs::Status::InvalidArgument;
    std::memcpy(mem_ + off, d, n);
    return adcs::Status::Ok;
  }

 private:
  std::uint8_t mem_[64 * 64];
};

class ProcessSwitch final : public adcs::sim::PowerSwitch {
 public:
  std::string cmd[3];
  pid_t pid[3] = {-1, -1, -1};
  bool on[3] = {false, false, false};
  unsigned resets = 0;

  void set(int b, bool v) override {
    on[b] = v;
    if (v) {
      start(b);
    } else if (pid[b] > 0) {
      ::kill(pid[b], SIGKILL);  // power cut
      ::waitpid(pid[b], nullptr, 0);
      std::fprintf(stderr, "adcs_eps: ADCS%d power off\n", b);
      pid[b] = -1;
    }
  }
  void start(int b) {
    if (cmd[b].empty() || pid[b] > 0) {
      std::fprintf(stderr, "adcs_eps: ADCS%d power on%s\n", b, cmd[b].empty() ? " (no process configured)" : "");
      return;
    }
    pid[b] = ::fork();
    if (pid[b] == 0) {
      const std::string sh = "exec " + cmd[b];
      ::execl("/bin/sh", "sh", "-c", sh.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::fprintf(stderr, "adcs_eps: ADCS%d power on (pid %d)\n", b, static_cast<int>(pid[b]));
  }
  /// A powered board that exited by itself (reboot) comes back: its MCU was reset.
  void reap() {
    for (int b = 1; b <= 2; ++b) {
      int st = 0;
      if (pid[b] > 0 && ::waitpid(pid[b], &st, WNOHANG) == pid[b]) {
        pid[b] = -1;
        if (on[b]) {
          ++resets;
          std::fprintf(stderr, "adcs_eps: ADCS%d exited (status %d) while powered: restarting\n", b, st);
          start(b);
        }
      }
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string bus_spec = "udp:47000", eeprom, key, adcs1, adcs2;
  int version = 2;
  CLI::App cli{"adcs_eps: simulated EPS (ADCS power switches, default board) as a CSP node"};
  cli.add_option("--bus", bus_spec, "CAN backend: udp:PORT or socketcan:IFACE")->capture_default_str();
  cli.add_option("--csp-version", version, "CSP wire version 1 or 2")->check(CLI::IsMember({1, 2}))->capture_default_str();
  cli.add_option("--eeprom", eeprom, "EPS EEPROM image file (default: RAM)");
  cli.add_option("--provision-key", key, "session key file written into a key-less EEPROM");
  cli.add_option("--adcs1", adcs1, "shell command run while ADCS1 is powered");
  cli.add_option("--adcs2", adcs2, "shell command run while ADCS2 is powered");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::string err;
  auto bus = adcs::hal::open_can_backend(bus_spec, err);
  if (!bus) {
    std::fprintf(stderr, "adcs_eps: cannot open bus '%s': %s\n", bus_spec.c_str(), err.c_str());
    return 2;
  }
  RamNvm ram;
  std::unique_ptr<adcs::hal::FileNvm> file;
  if (!eeprom.empty()) {
    file = std::make_unique<adcs::hal::FileNvm>(eeprom, 64, 64);
    if (!file->healthy()) {
      std::fprintf(stderr, "adcs_eps: cannot open EEPROM image '%s'\n", eeprom.c_str());
      return 2;
    }
  }
  ProcessSwitch sw;
  sw.cmd[1] = adcs1;
  sw.cmd[2] = adcs2;
  adcs::sim::EpsCore eps(file ? static_cast<adcs::hal::Nvm&>(*file) : ram, sw);
  (void)eps.init();
  if (!key.empty()) {
    try {
      const adcs::ground::KeyFile k = adcs::ground::read_key_file(key);
      if (eps.provision_key(k.id, k.key.data()) != adcs::Status::Ok) {
        std::fprintf(stderr, "adcs_eps: the EEPROM holds another key\n");
        return 2;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "adcs_eps: %s\n", e.what());
      return 2;
    }
  }
  const adcs::csp::Version v = version == 1 ? adcs::csp::Version::V1 : adcs::csp::Version::V2;
  adcs::csp::CanInterface can_if(*bus, {v, adcs::dict::node::kEpsAddress});
  struct Sys final : adcs::csp::SystemControl {
    void request_reboot() override {}
    void request_shutdown() override {}
    std::uint32_t memfree_bytes() const override { return 0; }
    std::uint32_t buffers_free() const override { return 0; }
    std::size_t task_list(char* out, std::size_t cap) const override {
      const char t[] = "eps: power switches\n";
      const std::size_t n = sizeof t - 1 < cap ? sizeof t - 1 : cap;
      std::memcpy(out, t, n);
      return n;
    }
  } sys;
  adcs::csp::IdentInfo ident;
  ident.hostname = "eps";
  ident.model = "adcs simulated eps";
  ident.revision = "sim";
  ident.dictionary_hash = adcs::dict::kDictionaryHash;
  adcs::csp::Services services(ident, sys);
  adcs::csp::Router router({v, adcs::dict::node::kEpsAddress}, can_if.sink(), &services);
  adcs::csp::Socket tc;
  if (router.bind(adcs::dict::kTelecommandPort, tc) != adcs::Status::Ok) return 1;
  adcs::hal::HostClock clock;
  std::printf("adcs_eps: ready address=%u bus=%s powered=0x%x default=ADCS%u\n", adcs::dict::node::kEpsAddress,
              bus->describe().c_str(), eps.powered(), eps.default_adcs());
  std::fflush(stdout);
  std::vector<std::uint8_t> reply;
  while (g_stop == 0) {
    pollfd pfd{bus->fd(), POLLIN, 0};
    (void)::poll(&pfd, 1, 5);
    const std::uint64_t now = clock.now_us();
    adcs::csp::Packet p;
    for (int k = 0; k < 16 && can_if.poll(now, p) == adcs::Status::Ok; ++k) {
      (void)router.input(p, now, can_if.counters());
      adcs::csp::Packet req;
      while (tc.recv(req)) {
        std::uint8_t hdr[adcs::modes::kAuthHeaderSize];
        adcs::modes::auth_header(req.id.src, req.id.dst, req.id.sport, hdr);
        const adcs::modes::TcFrame f{hdr, sizeof hdr, req.id.dport, req.data, req.length};
        eps.command(f, reply);
        adcs::csp::Packet out;
        out.length = static_cast<std::uint16_t>(reply.size() < adcs::csp::kMtu ? reply.size() : adcs::csp::kMtu);
        std::memcpy(out.data, reply.data(), out.length);
        out.id.prio = req.id.prio;
        out.id.dst = req.id.src;
        out.id.dport = req.id.sport;
        out.id.sport = req.id.dport;
        out.id.flags = req.id.flags;
        (void)router.sendto(out);
      }
    }
    can_if.tick(now);
    router.tick(now);
    sw.reap();
  }
  sw.set(1, false);
  sw.set(2, false);
  const auto& n = eps.counters();
  std::fprintf(stderr, "adcs_eps: stopped: accepted=%u rejected=%u auth_refused=%u switch_events=%u resets=%u\n",
               n.accepted, n.rejected, n.auth_refused, n.switch_events, sw.resets);
  return 0;
}
