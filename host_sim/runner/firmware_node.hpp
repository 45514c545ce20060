// One firmware board (ADCS1 or ADCS2 application) run by the simulator: the application
// code of the images (firmware/adcs1, firmware/adcs2) on a SimBoard (host_sim/devices: HAL
// objects backed by device models, sharing one SimActuators). The runner advances board time
// in lockstep with the physics.
//
// Resets are real: the SimBoard (devices, EEPROM contents, watchdog model) survives, the
// application object is destroyed and constructed again with the reset cause, so whatever
// the firmware persisted in the simulated EEPROM is what the new boot reads. On every reset
// the board's outputs go to their reset state first (driver enables low, ADCS2 releases the
// arbitration line), as the MCU's pins do. The watchdog model is checked after each pass: a
// hung application (hang(), or a slot that stops running) resets the board (cause Watchdog).
// The board clock is the simulation time (monotonic across resets; the mode machine counts
// uptime from its power-on).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/core/stamped.hpp"
#include "drivers/hbridge/hbridge.hpp"
#include "firmware/common/board_app.hpp"
#include "firmware/common/detumble_chain.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "firmware/adcs2/pointing_task.hpp"
#include "firmware/common/mode_core.hpp"
#include "firmware/common/orbit_inputs.hpp"
#include "host_sim/devices/device_truth.hpp"
#include "host_sim/devices/sim_actuators.hpp"
#include "host_sim/devices/sim_board.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

/// One entry of a board's mode timeline: a transition of the mode machine, or a reset / power
/// loss (mode "off").
struct ModeTransition {
  double t_s = 0.0;     //!< [s] board time
  std::string mode;     //!< lower-case state name ("detumble", "idle", ...) or "off"
  std::string cause;    //!< modes::to_string(Cause), or "reset: watchdog" etc.
};

/// One FDI event of a board (modes::FdiEvent with the board time).
struct FdiRecord {
  double t_s = 0.0;   //!< [s]
  modes::FdiEvent event{};
};

class FirmwareNode {
 public:
  virtual ~FirmwareNode() = default;
  virtual const char* name() const = 0;
  virtual SimBoard& board() = 0;
  /// Sets the board clock to t_us and runs one pass of the main loop (due slots).
  virtual void poll_at(TimeUs t_us) = 0;
  /// Mode of the board's mode machine in lower case ("detumble", "idle", "diagnostics", ...),
  /// "off" while unpowered, "none" while the bench flag firmware.detumble_enabled is false.
  virtual const char* mode() const = 0;
  /// Actuation edges of the current period [us, board time]: coils off, magnetometer window.
  virtual drivers::ActuationWindow window() const = 0;
  /// The detumble chain's telemetry (measured field, commanded dipole, detumbled flag).
  virtual const fw::DetumbleTelemetry& telemetry() const = 0;
  /// [mW] board electronics power (processor, transceiver, sensors), not the coils.
  virtual double board_power_mW() const = 0;
  virtual std::uint32_t control_cycles() const = 0;

  // --- modes, resets, faults (issue F) ---
  /// The application's mode core; nullptr while the board is unpowered.
  virtual const fw::ModeCore* mode_core() const = 0;
  virtual fw::ModeCore* mode_core() = 0;
  /// ADCS2 attitude estimation task (issue G); nullptr on ADCS1 or while unpowered.
  virtual fw::EstimationTask* estimation() { return nullptr; }
  /// ADCS2: the estimator's set-up from the scenario (sensors, tuning, the start epoch as the
  /// time reference, the scenario's TLE as the default orbit), handed to the application at
  /// once and again at every boot (fw::Adcs2App::set_estimation_config: a TLE stored by
  /// ADCS_TLE wins over the default, so a reset keeps the uploaded orbit). The simulator gives
  /// the time at every boot, as a time source would; flight has to TIME_SYNC after a reset.
  /// Returns the application's status (ADCS1: Ok, nothing to do).
  virtual Status set_estimation(const fw::EstimationConfig& /*base*/) { return Status::Ok; }
  /// ADCS2's orbit and clock inputs (the application: ADCS_TLE, TIME_SYNC); nullptr on ADCS1
  /// or while unpowered. Rebuilt at every boot, like the application.
  virtual fw::OrbitInputs* orbit_inputs() { return nullptr; }
  /// ADCS2 pointing task (issue H); nullptr on ADCS1 or while unpowered.
  virtual const fw::PointingTask* pointing() const { return nullptr; }
  /// Transitions and resets since the start of the run, oldest first.
  virtual const std::vector<ModeTransition>& transitions() const = 0;
  /// FDI events (faults latched, magnetometer / driver switches) since the start of the run.
  virtual const std::vector<FdiRecord>& fdi_events() const = 0;
  /// MCU reset now (cause as the reset controller reports it); the board boots at once.
  /// Nothing happens while the board is unpowered.
  virtual void reset(TimeUs t_us, modes::ResetCause cause) = 0;
  /// Power loss for off_s seconds (brown-out / EPS power cycle); boots with cause Brownout.
  virtual void power_cycle(TimeUs t_us, double off_s) = 0;
  /// The firmware stops running (a slot that never returns) for hang_s seconds, outputs frozen.
  virtual void hang(TimeUs t_us, double hang_s) = 0;
  virtual bool powered() const = 0;
  virtual std::uint32_t resets() const = 0;           //!< all causes
  virtual std::uint32_t watchdog_resets() const = 0;
  /// Sum over all boots of ModeCore::counters().faults_detected.
  virtual std::uint32_t faults_detected() const = 0;
  /// Driver enables of this board high right now (whether or not the arbitration passes them).
  virtual bool enables_high() const = 0;

  // --- CSP node on the bus (host_sim/runner/bus_node.hpp) ---
  /// The application's slot counters; nullptr while unpowered.
  virtual const fw::AppCounters* app_counters() const = 0;
  /// Raw counts of magnetometer unit 0/1 in the last control period (invalid while unpowered).
  virtual drivers::MagCounts mag_counts(int unit) const = 0;
  /// The |ω| the application gives its mode machine (invalid on ADCS1).
  virtual modes::RateInput rate() const = 0;
  /// Bench |ω| for a node without physics (ADCS2; ignored on ADCS1); kept across resets.
  virtual void set_bench_rate(const modes::RateInput& w) = 0;
  /// Boots so far (1 after construction; +1 per reset or power return).
  virtual std::uint32_t boots() const = 0;
};

struct NodeOptions {
  fw::StartMode start = fw::StartMode::Detumble;  //!< scenario firmware.start_mode
  bool detumble_enabled = true;                   //!< scenario firmware.detumble_enabled
  hal::Nvm* eeprom = nullptr;  //!< board EEPROM instead of the SimBoard's (./adcs node --eeprom FILE)
};

/// SimBoard configuration of a board from the scenario's sensor errors; seed per board.
SimBoardConfig board_config(int board, const Scenario& s);

/// "detumble" or "boot" -> StartMode; throws std::invalid_argument otherwise.
fw::StartMode parse_start_mode(const std::string& s);

/// "adcs1" or "adcs2"; throws std::invalid_argument otherwise.
std::unique_ptr<FirmwareNode> make_firmware_node(const std::string& board, const Scenario& s,
                                                 SimActuators& actuators);
/// Same with explicit options (tests).
std::unique_ptr<FirmwareNode> make_firmware_node(const std::string& board, const Scenario& s,
                                                 SimActuators& actuators, const NodeOptions& options);

}  // namespace adcs::sim
