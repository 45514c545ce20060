// adcs_node (./adcs node): one board application as a CSP node on a CAN backend (udp:PORT
// loopback bus or socketcan:IFACE), without physics: the firmware app of the simulator
// (host_sim/runner FirmwareNode on a SimBoard whose devices see a fixed truth: constant
// field, the --rate-mdps rate, no Sun) with the CSP wiring of ./adcs sim --bus
// (host_sim/runner/bus_node.hpp): the dispatcher acts on the app's ModeCore, parameter store
// in --eeprom FILE (else the board's RAM EEPROM model). Board time = wall time since start.
// Answers the standard CSP services and the dictionary ports until SIGINT/SIGTERM (exit 0)
// or an authenticated reboot/shutdown request (exit 0, or re-exec itself with --on-reboot
// restart). Prints one "adcs_node: ready ..." line on stdout when it listens; mode
// transitions go to stderr. Exit 2: usage error, bus could not be opened, or a key file is
// unusable.
#include <poll.h>
#include <sys/sysinfo.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "can_protocol/dictionary/dictionary_gen.hpp"
#include "ground/key_file.hpp"
#include "hal/host/can/can_backend.hpp"
#include "hal/host/file_nvm.hpp"
#include "host_sim/runner/bus_node.hpp"
#include "estimation/time/calendar.hpp"
#include "host_sim/devices/sim_board.hpp"
#include "host_sim/runner/firmware_node.hpp"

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

/// Fixed truth of a node without physics: a constant 45 uT field, the bench rate about z,
/// the Sun on +x in eclipse (no sun-sensor currents).
adcs::sim::DeviceTruth static_truth(double t_s, int rate_mdps) {
  adcs::sim::DeviceTruth d;
  d.t_s = t_s;
  d.b_B = adcs::math::Vec3d(20e-6, 10e-6, -39e-6);
  d.omega_BN_B = adcs::math::Vec3d(0.0, 0.0, rate_mdps > 0 ? rate_mdps * 1e-3 * M_PI / 180.0 : 0.0);
  d.illumination = 0.0;
  d.sun_irradiance = 0.0;
  return d;
}

/// One main-loop pass at board time t_us on the fixed truth. The actuation edges of the
/// current period (coils off, magnetometer window) that fall in (from_us, t_us) get a pass at
/// their exact board time first, as the simulator's runner does: with 5 ms passes alone the
/// magnetometer could be read while a coil is still on, and the FDI would call it noisy.
void poll_through(adcs::sim::FirmwareNode& fw, adcs::TimeUs from_us, adcs::TimeUs t_us, int rate_mdps) {
  const adcs::drivers::ActuationWindow w = fw.window();
  if (w.valid) {
    for (const adcs::TimeUs e : {w.t_off_us, w.t_measure_us}) {
      if (e > from_us && e < t_us) {
        fw.board().update_truth(static_truth(static_cast<double>(e) * 1e-6, rate_mdps));
        fw.poll_at(e);
      }
    }
  }
  fw.board().update_truth(static_truth(static_cast<double>(t_us) * 1e-6, rate_mdps));
  fw.poll_at(t_us);
}

void print_transitions(const adcs::sim::FirmwareNode& fw, std::size_t& shown, std::size_t& faults) {
  for (const auto& f = fw.fdi_events(); faults < f.size(); ++faults) {
    std::fprintf(stderr, "adcs_node: %s t=%.1f s FDI kind %u unit %u detail %u\n", fw.name(), f[faults].t_s,
                 static_cast<unsigned>(f[faults].event.kind), f[faults].event.unit, f[faults].event.detail);
  }
  const auto& tl = fw.transitions();
  for (; shown < tl.size(); ++shown) {
    std::fprintf(stderr, "adcs_node: %s t=%.1f s mode %s (%s)\n", fw.name(), tl[shown].t_s, tl[shown].mode.c_str(),
                 tl[shown].cause.c_str());
  }
}

int run(const Options& o, char** argv) {
  using adcs::csp::Version;
  adcs::sim::BusNodeConfig cfg;
  try {
    cfg = adcs::sim::bus_node_config(o.board, o.address, o.version == 1 ? Version::V1 : Version::V2);
    if (!o.root_key.empty()) {
      const adcs::ground::KeyFile root = adcs::ground::read_key_file(o.root_key);
      cfg.keys.has_root = true;
      std::copy(root.key.begin(), root.key.end(), cfg.keys.root.begin());
    }
    if (!o.provision_key.empty()) {
      const adcs::ground::KeyFile session = adcs::ground::read_key_file(o.provision_key);
      cfg.keys.session_id = session.id;
      std::copy(session.key.begin(), session.key.end(), cfg.keys.session.begin());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adcs_node: %s\n", e.what());
    return 2;
  }
  cfg.node.memfree = &host_memfree;
  std::string err;
  auto bus = adcs::hal::open_can_backend(o.bus, err);
  if (!bus) {
    std::fprintf(stderr, "adcs_node: cannot open bus '%s': %s\n", o.bus.c_str(), err.c_str());
    return 2;
  }
  std::unique_ptr<adcs::hal::FileNvm> file;
  if (!o.eeprom.empty()) {
    file = std::make_unique<adcs::hal::FileNvm>(o.eeprom, kEepromPage, kEepromPages);
    if (!file->healthy()) {
      std::fprintf(stderr, "adcs_node: cannot open EEPROM image '%s'\n", o.eeprom.c_str());
      return 2;
    }
  }
  // The flight cold boot (DIAGNOSTICS on the simulated magnetometers, then the §6.8 timer).
  adcs::sim::Scenario sc;
  adcs::sim::SimActuators actuators;
  adcs::sim::NodeOptions no;
  no.start = adcs::fw::StartMode::Boot;
  no.eeprom = file.get();
  auto t0 = std::chrono::steady_clock::now();
  adcs::TimeUs boot_us = 0;  // board time the fast-forwarded boot took
  const auto now_us = [&] {
    return boot_us + static_cast<adcs::TimeUs>(
                         std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0)
                             .count());
  };
  std::unique_ptr<adcs::sim::FirmwareNode> fw;
  try {
    fw = adcs::sim::make_firmware_node(o.board, sc, actuators, no);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adcs_node: %s app init failed: %s\n", o.board.c_str(), e.what());
    return 1;
  }
  fw->set_bench_rate({o.rate_mdps, o.rate_mdps >= 0});
  if (o.diag == "fail") {  // both magnetometers dead: DIAGNOSTICS fails, actuators prohibited
    fw->board().magnetometer(0).set_failed(true);
    fw->board().magnetometer(1).set_failed(true);
  }
  if (o.diag == "gyro_stuck" && fw->estimation() != nullptr) {
    // ADCS2 sensors on (the estimator's drivers need a TLE: AAUSAT-II, seed 001 §2.1.2) and the
    // x gyro output frozen at its present voltage: the DIAGNOSTICS gyro check fails "x stuck"
    // (telemetry diag_gyro, docs/MODES.md), the other checks pass.
    adcs::fw::EstimationConfig ec;
    ec.tle_line1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
    ec.tle_line2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";
    adcs::est::CalendarDate d;
    d.year = 2009; d.month = 10; d.day = 6; d.hour = 20; d.minute = 11;
    ec.utc_at_t0 = adcs::est::jd_from_calendar(d).value();
    if (!adcs::ok(fw->estimation()->configure(ec, &fw->board().adc()))) {
      std::fprintf(stderr, "adcs_node: --diag gyro_stuck: estimation not configured\n");
      return 1;
    }
    const double v = fw->board().sim_adc().source(adcs::sim::kAdcGyro)();
    fw->board().sim_adc().connect(adcs::sim::kAdcGyro, [v]() { return v; });
  }
  // Power-on and DIAGNOSTICS (3 s of magnetometer samples) fast-forwarded on board time
  // before the node joins the bus: the node answers from IDLE (or DETUMBLE) at once.
  for (int k = 0; k < 4000; ++k) {  // <= 20 s of board time, 5 ms passes as in the loop below
    const std::string m = fw->mode();
    if (m != "off" && m != "diagnostics" && k > 0) break;
    boot_us += 5000;
    poll_through(*fw, boot_us - 5000, boot_us, o.rate_mdps);
  }
  t0 = std::chrono::steady_clock::now();
  adcs::sim::BusNode node(*fw, *bus, cfg);
  (void)node.step(boot_us);
  if (node.status() == adcs::Status::InvalidArgument) {
    std::fprintf(stderr, "adcs_node: cannot bind the dictionary ports\n");
    return 1;
  }
  if (!adcs::ok(node.status())) {
    std::fprintf(stderr, "adcs_node: key provisioning refused (%s): the EEPROM holds another key; use REKEY\n",
                 adcs::to_string(node.status()));
    return 2;
  }
  std::printf("adcs_node: ready board=%s address=%u csp=v%d bus=%s dictionary=0x%08X key_id=%u\n", o.board.c_str(),
              cfg.node.address, o.version, bus->describe().c_str(), adcs::dict::kDictionaryHash,
              node.core()->key_id());
  std::fflush(stdout);
  std::size_t shown = 0, faults = 0;
  adcs::node::Request req = adcs::node::Request::None;
  adcs::TimeUs last_us = boot_us;
  while (g_stop == 0 && req == adcs::node::Request::None) {
    pollfd pfd{bus->fd(), POLLIN, 0};
    (void)::poll(&pfd, 1, 5);  // 5 ms: the 10 Hz slot is released on time, replies are prompt
    const adcs::TimeUs t = now_us();
    poll_through(*fw, last_us, t, o.rate_mdps);
    last_us = t;
    req = node.step(t);
    print_transitions(*fw, shown, faults);
  }
  const adcs::node::NodeCore* core = node.core();
  const auto& c = core->if_counters();
  std::fprintf(stderr,
               "adcs_node: %s: rx_packets=%u tx_packets=%u rx_frames=%u frame_errors=%u drops=%u "
               "overflows=%u pool_exhausted=%u control_cycles=%u tc_accepted=%u tc_rejected=%u auth_refused=%u\n",
               req == adcs::node::Request::Reboot     ? "reboot requested"
               : req == adcs::node::Request::Shutdown ? "shutdown requested"
                                                      : "stopped by signal",
               c.rx_packets, c.tx_packets, c.rx_frames, c.frame_errors, c.drops, c.overflows,
               c.pool_exhausted, fw->control_cycles(), core->tc_counters().accepted,
               core->tc_counters().rejected, core->tc_counters().auth_refused);
  if (req == adcs::node::Request::Reboot && o.on_reboot == "restart") {
    bus.reset();  // free the bus slot before the fresh image joins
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
      ->check(CLI::IsMember({"pass", "fail", "gyro_stuck"}))->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return run(o, argv);
}
