// adcs_node (./adcs node): the host build of a board application as a bare CSP node on a
// CAN backend (udp:PORT loopback bus or socketcan:IFACE), without physics. Runs the app's
// 10 Hz / 1 Hz scheduler, the mode machine, the parameter store (--eeprom FILE, else RAM)
// and the authenticated telecommand dispatcher; answers the standard CSP services and the
// dictionary ports until SIGINT/SIGTERM (exit 0) or an authenticated reboot/shutdown request
// (exit 0, or re-exec itself with --on-reboot restart). Prints one "adcs_node: ready ..."
// line on stdout when it listens; mode transitions go to stderr. Exit 2: usage error, bus
// could not be opened, or a key file is unusable.
#include <poll.h>
#include <sys/sysinfo.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "can_protocol/dictionary/dictionary_gen.hpp"
#include "firmware/adcs1/adcs1_app.hpp"
#include "ground/key_file.hpp"
#include "hal/host/file_nvm.hpp"
#include "firmware/adcs2/adcs2_app.hpp"
#include "hal/host/can/can_backend.hpp"
#include "hal/host/host_clock.hpp"
#include "host_sim/devices/sim_flash.hpp"
#include "host_sim/node/node_core.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int /*sig*/) { g_stop = 1; }

std::uint32_t host_memfree() {
  struct sysinfo si {};
  if (sysinfo(&si) != 0) {
    return 0;
  }
  const unsigned long long b = static_cast<unsigned long long>(si.freeram) * si.mem_unit;
  return b > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<std::uint32_t>(b);
}

struct Options {
  std::string board;
  std::string bus = "udp:47000";
  int version = 2;
  int address = -1;
  std::string on_reboot = "exit";
  std::string eeprom;         //!< parameter-store image file ("" = RAM, lost at exit)
  std::string provision_key;  //!< session key file written into a blank EEPROM at start
  std::string root_key;       //!< root key file (the flash provisioning area of a board)
  int rate_mdps = -1;         //!< fixed |omega| for the mode machine, -1: no rate
  std::string diag = "pass";
};

constexpr std::size_t kEepromPage = 64;
constexpr std::size_t kEepromPages = 64;  //!< 4 KiB (the parameter store needs 18 pages)

/// RAM EEPROM (erased 0xFF) when no --eeprom file is given.
class RamNvm final : public adcs::hal::Nvm {
 public:
  std::size_t page_size() const override { return kEepromPage; }
  std::size_t page_count() const override { return kEepromPages; }
  adcs::Status read(std::size_t off, std::uint8_t* d, std::size_t n) override {
    if (off + n > sizeof mem_) return adcs::Status::OutOfRange;
    std::memcpy(d, mem_ + off, n);
    return adcs::Status::Ok;
  }
  adcs::Status write_page(std::size_t off, const std::uint8_t* d, std::size_t n) override {
    if (off + n > sizeof mem_ || n == 0 || off / kEepromPage != (off + n - 1) / kEepromPage) {
      return adcs::Status::InvalidArgument;
    }
    std::memcpy(mem_ + off, d, n);
    return adcs::Status::Ok;
  }

 private:
  std::uint8_t mem_[kEepromPage * kEepromPages] = {};
  bool init_ = [this] { std::memset(mem_, 0xFF, sizeof mem_); return true; }();
};

void print_events(adcs::node::NodeCore& node, const char* name) {
  adcs::modes::Event e;
  while (node.pop_event(e)) {
    if (e.command && e.reject != adcs::modes::Reject::None) {
      continue;  // refusals are counted in telemetry and answered on the bus
    }
    std::fprintf(stderr, "adcs_node: %s t=%.1f s mode %s -> %s (%s)\n", name, static_cast<double>(e.t_ms) / 1000.0,
                 adcs::modes::to_string(e.from), adcs::modes::to_string(e.to), adcs::modes::to_string(e.cause));
  }
}

const adcs::dict::NodeSpec* find_node(const std::string& name) {
  for (const adcs::dict::NodeSpec& n : adcs::dict::kNodes) {
    if (name == n.name && n.mask != 0u) {
      return &n;
    }
  }
  return nullptr;
}

template <class App>
int run(const Options& o, const adcs::dict::NodeSpec& spec, char** argv) {
  using adcs::csp::Version;
  std::string err;
  auto bus = adcs::hal::open_can_backend(o.bus, err);
  if (!bus) {
    std::fprintf(stderr, "adcs_node: cannot open bus '%s': %s\n", o.bus.c_str(), err.c_str());
    return 2;
  }
  adcs::hal::HostClock clock;
  App app(clock);
  if (!adcs::ok(app.init())) {
    std::fprintf(stderr, "adcs_node: %s app init failed\n", spec.name);
    return 1;
  }
  adcs::csp::IdentInfo ident;
  ident.hostname = spec.name;
  ident.model = "adcs host node";
  ident.revision = ADCS_FW_VERSION_STR;
  ident.date = __DATE__;
  ident.time = __TIME__;
  ident.firmware_version = ADCS_FW_VERSION_NUM;
  ident.dictionary_hash = adcs::dict::kDictionaryHash;
  adcs::node::NodeConfig cfg;
  cfg.version = o.version == 1 ? Version::V1 : Version::V2;
  cfg.address = static_cast<std::uint16_t>(o.address >= 0 ? o.address : spec.address);
  cfg.board = spec.mask == adcs::dict::node::kAdcs1Mask ? adcs::modes::Board::Adcs1 : adcs::modes::Board::Adcs2;
  cfg.task_names = "main loop: csp poll, control 10 Hz, slow 1 Hz";
  cfg.memfree = &host_memfree;
  cfg.rate = {o.rate_mdps, o.rate_mdps >= 0};
  cfg.diag = o.diag == "fail" ? adcs::modes::DiagResult::FailNoWorkingSet : adcs::modes::DiagResult::Pass;
  adcs::ground::KeyFile root, session;
  try {
    if (!o.root_key.empty()) {
      root = adcs::ground::read_key_file(o.root_key);
      cfg.root_key = root.key.data();
    }
    if (!o.provision_key.empty()) {
      session = adcs::ground::read_key_file(o.provision_key);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adcs_node: %s\n", e.what());
    return 2;
  }
  RamNvm ram;
  std::unique_ptr<adcs::hal::FileNvm> file;
  if (!o.eeprom.empty()) {
    file = std::make_unique<adcs::hal::FileNvm>(o.eeprom, kEepromPage, kEepromPages);
    if (!file->healthy()) {
      std::fprintf(stderr, "adcs_node: cannot open EEPROM image '%s'\n", o.eeprom.c_str());
      return 2;
    }
  }
  adcs::hal::Nvm& nvm = file ? static_cast<adcs::hal::Nvm&>(*file) : ram;
  adcs::node::NodeCore node(*bus, nvm, cfg, ident);
  const adcs::Status init = node.init(clock.now_us());
  if (init == adcs::Status::InvalidArgument) {
    std::fprintf(stderr, "adcs_node: cannot bind the dictionary ports\n");
    return 1;
  }
  if (!o.provision_key.empty()) {
    const adcs::Status ps = node.provision_key(session.id, session.key.data());
    if (!adcs::ok(ps)) {
      std::fprintf(stderr, "adcs_node: key provisioning refused (%s): the EEPROM holds another key; use REKEY\n",
                   adcs::to_string(ps));
      return 2;
    }
  }
  node.set_app_counters(&app.counters());
  // One-orbit ring log in the board's external flash (H.2.4: ADCS1 ≈1.3 MB at 10 Hz, ADCS2
  // ≈1 MB at 1 Hz), a RAM model here (lost at exit, like the default EEPROM).
  const bool adcs1 = cfg.board == adcs::modes::Board::Adcs1;
  adcs::sim::SimExternalFlash flash;  // 2 MiB, 4 KiB sectors
  const adcs::modes::RingLogConfig log_cfg{0, adcs::modes::log_sectors_for(adcs1 ? 1300000u : 1000000u,
                                                                           flash.sector_size())};
  if (!adcs::ok(node.attach_log(flash, log_cfg, adcs1 ? 100u : 1000u))) {
    std::fprintf(stderr, "adcs_node: cannot mount the ring log\n");
    return 1;
  }
  std::printf("adcs_node: ready board=%s address=%u csp=v%d bus=%s dictionary=0x%08X key_id=%u\n", spec.name,
              cfg.address, o.version, bus->describe().c_str(), adcs::dict::kDictionaryHash, node.key_id());
  std::fflush(stdout);
  while (g_stop == 0 && node.pending_request() == adcs::node::Request::None) {
    pollfd pfd{bus->fd(), POLLIN, 0};
    (void)::poll(&pfd, 1, 5);  // 5 ms: the 10 Hz slot is released on time, replies are prompt
    node.step(clock.now_us());
    app.poll();
    print_events(node, spec.name);
  }
  const auto req = node.pending_request();
  const auto& c = node.if_counters();
  std::fprintf(stderr,
               "adcs_node: %s: rx_packets=%u tx_packets=%u rx_frames=%u frame_errors=%u drops=%u "
               "overflows=%u pool_exhausted=%u control_cycles=%u tc_accepted=%u tc_rejected=%u auth_refused=%u\n",
               req == adcs::node::Request::Reboot     ? "reboot requested"
               : req == adcs::node::Request::Shutdown ? "shutdown requested"
                                                      : "stopped by signal",
               c.rx_packets, c.tx_packets, c.rx_frames, c.frame_errors, c.drops, c.overflows,
               c.pool_exhausted, app.counters().control_cycles, node.tc_counters().accepted,
               node.tc_counters().rejected, node.tc_counters().auth_refused);
  if (req == adcs::node::Request::Reboot && o.on_reboot == "restart") {
    bus.reset();  // free the bus slot before the new image joins
    std::fprintf(stderr, "adcs_node: restarting\n");
    ::execv("/proc/self/exe", argv);
    std::perror("adcs_node: execv");
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App cli{"adcs_node: a board application as a bare CSP node (no physics)"};
  cli.add_option("--board", o.board, "adcs1 or adcs2")->required()->check(CLI::IsMember({"adcs1", "adcs2"}));
  cli.add_option("--bus", o.bus, "CAN backend: udp:PORT or socketcan:IFACE")->capture_default_str();
  cli.add_option("--csp-version", o.version, "CSP wire version 1 or 2")->check(CLI::IsMember({1, 2}))->capture_default_str();
  cli.add_option("--address", o.address, "CSP address (default: the dictionary's for the board)")->check(CLI::Range(0, 31));
  cli.add_option("--on-reboot", o.on_reboot, "on a reboot request: exit (status 0) or restart (re-exec)")
      ->check(CLI::IsMember({"exit", "restart"}))->capture_default_str();
  cli.add_option("--eeprom", o.eeprom, "parameter-store image file (created erased); default: RAM (lost at exit)");
  cli.add_option("--provision-key", o.provision_key,
                 "integration-time provisioning: write this session key file into a key-less EEPROM");
  cli.add_option("--root-key", o.root_key, "root key file (the board's write-protected flash area; enables REKEY)");
  cli.add_option("--rate-mdps", o.rate_mdps, "fixed angular rate for the mode machine [mdeg/s] (default: no rate)")
      ->check(CLI::Range(0, 720000));
  cli.add_option("--diag", o.diag, "DIAGNOSTICS result of this device-less node")
      ->check(CLI::IsMember({"pass", "fail"}))->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const adcs::dict::NodeSpec* spec = find_node(o.board);
  if (spec == nullptr) {
    std::fprintf(stderr, "adcs_node: board '%s' is not in the dictionary\n", o.board.c_str());
    return 2;
  }
  return o.board == "adcs1" ? run<adcs::fw::Adcs1App>(o, *spec, argv)
                            : run<adcs::fw::Adcs2App>(o, *spec, argv);
}
