// The CSP node wiring of host_sim/node (NodeCore: CanInterface + Router + Services, the
// dictionary ports, the dump port) attached to a firmware board of the simulator
// (FirmwareNode), so the ground tool commands the real application: the dispatcher acts on
// the application's ModeCore through fw::AppTcTarget (no second mode machine, one parameter
// store: the board's EEPROM). Used by `./adcs sim SCENARIO --bus udp:PORT` (SimBus, every
// board of the scenario at its dictionary address) and by `./adcs node` (one board, no
// physics). Host code.
//
// A reset of the board destroys the application; the node is built again at the next step
// on the fresh ModeCore (reassembly state and SAMPLE are lost, the EEPROM — with the TLE of
// ADCS_TLE — and the ring log in the board's external flash survive), as on the hardware.
// ADCS_TLE and TIME_SYNC reach ADCS2's estimator through the application's own
// fw::OrbitInputs (FirmwareNode::orbit_inputs), the flight path; a CSP reboot/shutdown is
// recorded as commanded in the boot record before the reset (NodeCore).
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware/common/app_tc_target.hpp"
#include "hal/host/can/can_backend.hpp"
#include "host_sim/env/environment_model.hpp"
#include "host_sim/node/app_node.hpp"
#include "host_sim/runner/firmware_node.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

struct BusKeys {
  std::uint8_t session_id = 0;                  //!< 0: no key provisioned (mutating commands refused)
  std::array<std::uint8_t, 32> session{};       //!< written into a key-less EEPROM at each boot
  bool has_root = false;
  std::array<std::uint8_t, 32> root{};          //!< the board's flash root key (REKEY)
};

struct BusNodeConfig {
  node::NodeConfig node{};     //!< version, address, board, ps text, memfree (root_key: from keys)
  csp::IdentInfo ident{};
  BusKeys keys{};
  bool ring_log = true;        //!< one-orbit ring log in the board's external flash (H.2.4)
};

/// Build the NodeConfig/IdentInfo of a dictionary board ("adcs1"/"adcs2"); address < 0: the
/// dictionary's. Throws std::invalid_argument for a board the dictionary does not have.
BusNodeConfig bus_node_config(const std::string& board, int address, csp::Version v);

class BusNode {
 public:
  BusNode(FirmwareNode& fw, hal::CanController& can, const BusNodeConfig& cfg);
  /// After the board's poll at t_us: (re)build the node after a boot, feed the application's
  /// rate and log inputs, serve the bus. Returns the reboot/shutdown request of this pass.
  node::Request step(TimeUs t_us);
  /// nullptr while the board is unpowered.
  const node::NodeCore* core() const { return node_ ? &node_->node() : nullptr; }
  /// Non-Ok if the last (re)build failed (ports, key provisioning, ring log).
  Status status() const { return status_; }
  const char* name() const { return fw_.name(); }
  std::uint16_t address() const { return cfg_.node.address; }

 private:
  void rebuild(TimeUs t_us);
  node::LogInputs log_inputs();

  FirmwareNode& fw_;
  hal::CanController& can_;
  BusNodeConfig cfg_;
  std::optional<node::AppNode> node_;
  std::uint32_t boots_seen_ = 0;
  Status status_ = Status::Ok;
};

/// Every board of a simulation on one CAN bus spec ("udp:PORT", "socketcan:IFACE"), each with
/// its own controller at its dictionary address; reboot requests reset the board (cause
/// Software), shutdown requests too (the EPS owns the power, host_sim/eps).
class SimBus {
 public:
  SimBus(const std::string& spec, std::vector<std::unique_ptr<FirmwareNode>>& nodes, const Scenario& sc,
         const BusKeys& keys);
  /// Serve every node once at board time t_us.
  void step(TimeUs t_us);
  /// Until the wall clock reaches `until`: wait on the bus (<= 5 ms at a time) and serve it,
  /// the boards staying at t_us (real-time pacing of the runner).
  void serve_until(std::chrono::steady_clock::time_point until, TimeUs t_us);
  /// "adcs1@4,adcs2@5 on udp:47000 (loopback)"
  std::string describe() const;

 private:
  std::vector<std::unique_ptr<FirmwareNode>>& nodes_;
  std::vector<std::unique_ptr<hal::CanBackend>> backends_;
  std::vector<std::unique_ptr<BusNode>> bus_nodes_;
  std::string spec_;
};

}  // namespace adcs::sim
