// Mode summary metrics (issue F, docs/SCENARIOS.md "summary.json"):
//
//   mode_timeline              first board: [[t_s, mode, cause], ...] (transitions and resets)
//   time_to_detumble_start_s   first board: first DETUMBLE entry [s]; null if never
//   detumble_resume_max_s      first board: worst time from a power-on after a reset (detumbling
//                              had started before it) to DETUMBLE again [s]; null if no such reset
//   faults_detected            FDI faults latched, all boards, all boots
//   resets                     resets and power cycles, all boards
//   coils_double_driven_periods  control periods in which both boards commanded their coil
//                              drivers on at overlapping times (must be 0: §3.5.2 arbitration)
// and per board in run.firmware.<board>: mode_timeline, resets, watchdog_resets,
// faults_detected, fdi_events ([t_s, kind, unit, detail]: modes::FdiEventKind 0 MagFault,
// 1 GyroFault, 2 CoilFault, 3 MagSwitched (detail = new unit, 255 none), 4 DriverSwitched,
// 5 GroundOverride; detail of a fault = modes::SensorFault/CoilFault), boot_count,
// last_reset_cause (modes::ResetCause).
#pragma once
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/runner/firmware_node.hpp"

namespace adcs::sim {

class ModeMetrics {
 public:
  /// After each control period [t0_us, t0_us + period): the boards' actuation windows.
  void update(const std::vector<std::unique_ptr<FirmwareNode>>& nodes);
  void write(nlohmann::ordered_json& summary, const std::vector<std::unique_ptr<FirmwareNode>>& nodes) const;
  /// Per-board entries for run.firmware.<board>.
  static void write_board(nlohmann::ordered_json& fw, const FirmwareNode& n);
  std::uint64_t double_driven_periods() const { return double_driven_; }

 private:
  std::uint64_t double_driven_ = 0;
};

/// Timeline helpers (also used by the tests).
nlohmann::ordered_json timeline_json(const std::vector<ModeTransition>& tl);
/// First DETUMBLE entry [s]; < 0 if none.
double first_detumble_s(const std::vector<ModeTransition>& tl);
/// Worst power-on -> DETUMBLE delay over the boots that follow a reset after detumbling had
/// started; < 0 if there is none. A boot that never reaches DETUMBLE counts as +inf.
double worst_resume_s(const std::vector<ModeTransition>& tl);

}  // namespace adcs::sim
