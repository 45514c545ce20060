// One firmware board (ADCS1 or ADCS2 application) run by the simulator: the application
// code of the images (firmware/adcs1, firmware/adcs2) on a SimBoard (host_sim/devices: HAL
// objects backed by device models, sharing one SimActuators). The runner advances board time
// in lockstep with the physics.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "common/core/stamped.hpp"
#include "drivers/hbridge/hbridge.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "firmware/common/detumble_chain.hpp"
#include "host_sim/devices/device_truth.hpp"
#include "host_sim/devices/sim_actuators.hpp"
#include "host_sim/devices/sim_board.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

class FirmwareNode {
 public:
  virtual ~FirmwareNode() = default;
  virtual const char* name() const = 0;
  virtual SimBoard& board() = 0;
  /// Sets the board clock to t_us and runs one pass of the main loop (due slots).
  virtual void poll_at(TimeUs t_us) = 0;
  /// Operating mode name: "detumble" while the detumble chain is enabled (the mode flag
  /// until issue F brings modes), else "none".
  virtual const char* mode() const = 0;
  /// Actuation edges of the current period [us, board time]: coils off, magnetometer window.
  virtual drivers::ActuationWindow window() const = 0;
  /// The detumble chain's telemetry (measured field, commanded dipole, detumbled flag).
  virtual const fw::DetumbleTelemetry& telemetry() const = 0;
  /// [mW] board electronics power (processor, transceiver, sensors), not the coils.
  virtual double board_power_mW() const = 0;
  virtual std::uint32_t control_cycles() const = 0;
  /// ADCS2 attitude estimation task (issue G); nullptr on ADCS1 or while unpowered.
  virtual fw::EstimationTask* estimation() { return nullptr; }
};

/// SimBoard configuration of a board from the scenario's sensor errors; seed per board.
SimBoardConfig board_config(int board, const Scenario& s);

/// "adcs1" or "adcs2"; throws std::invalid_argument otherwise.
std::unique_ptr<FirmwareNode> make_firmware_node(const std::string& board, const Scenario& s,
                                                 SimActuators& actuators);

}  // namespace adcs::sim
