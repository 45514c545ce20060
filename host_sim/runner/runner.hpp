// Lockstep execution of the physics and the firmware nodes (ADCS1, ADCS2) on a simulated
// clock. One control period (0.1 s, firmware/common/board_app.hpp kControlPeriodUs):
//   1. environment at t (orbit, field, Sun, eclipse, albedo, density)
//   2. every board: clock := t, main-loop pass; then clock := t + 50 ms (the 1 Hz slot's
//      phase), another pass
//   3. actuation of the period as constant-dipole segments (coil on-time, off-window); each
//      segment integrates the rigid body with τ = τ_dist(t) + m_seg × b_B(t) held
//   4. every outputs.log_period_s a CSV row (truth at t, before the step)
// Runs as fast as possible, or sleeps to a wall clock (realtime factor k: k simulated
// seconds per wall second). Deterministic: no wall time enters the log or the physics
// (except through telecommands when the boards are on a bus: RunOptions::bus; the bus is
// served after every period and while waiting for the wall clock).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/math/types.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

struct RunOptions {
  std::string out_dir;            //!< where log.csv and summary.json go; empty: no files
  bool write_log = true;
  bool progress = true;           //!< progress line on stderr
  double realtime_factor = 0.0;   //!< 0: as fast as possible (1 when `bus` is set)
  /// CAN bus spec ("udp:PORT"): every board becomes a CSP node at its dictionary address
  /// (host_sim/runner/bus_node.hpp); a "adcs_sim: ready bus ..." line goes to stdout.
  std::string bus;
  std::string bus_key;       //!< session key file provisioned into the boards (ground --key)
  std::string bus_root_key;  //!< root key file (REKEY)
};

/// Constant dipole over part of a control period.
struct ActuationSegment {
  double dt_s = 0.1;                             //!< [s]
  math::Vec3d dipole_B = math::Vec3d::Zero();    //!< [A m^2]
};

/// What the actuators did over one control period.
struct PeriodActuation {
  std::vector<ActuationSegment> segments;   //!< durations sum to the control period
  double coil_power_W = 0.0;                //!< [W] I²R, period average
  double driver_power_W = 0.0;              //!< [W] H-bridge drivers, period average
};

/// Runs the scenario; returns the summary (also written to out_dir/summary.json).
/// Keys: see docs/SCENARIOS.md "summary.json". Throws std::runtime_error on model errors.
nlohmann::ordered_json run_simulation(const Scenario& scenario, const RunOptions& options);

/// Writes j to path (2-space indent, trailing newline); throws on I/O errors.
void write_json(const std::string& path, const nlohmann::ordered_json& j);

}  // namespace adcs::sim
