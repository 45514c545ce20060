// ADCS2 gain schedule of the time-varying LQR (control/pointing/lqr.hpp; docs/POINTING.md
// "Firmware: LQR gain schedule"), stepped at 1 Hz by PointingTask while nadir pointing.
//
// A table of kLqrGainSlots gains (320 s at the 10 s grid) comes from a backward Riccati sweep
// along the field predicted over the horizon (300 × 10 s) by the onboard models
// (EstimationTask::predict_field_O_T). The work is spread over the 1 Hz steps:
//   - kSamplesPerStep predicted field samples per step (300 samples: 75 steps),
//   - then the sweep in one step,
// into the pending table, which becomes the active one at its start time t0. The next
// preparation starts then, for t0 + refresh (half the table: 160 s), so a table is always
// ready before the active one runs out. On the first step (or after a gap longer than the
// active table) the first table starts lead_s() after now; until then there is no gain and the
// pointing task uses the PD.
// A TLE or time-reference change reaches the gains with the next table (≤ 320 s).
// Capture (LqrConfig::waypoint_step_rad > 0): each sweep is about the waypoint
// lqr_waypoint(q_BO) of the body's attitude at the sweep, so a large error is closed by the LQR
// in steps of one table each (docs/POINTING.md "Session 8: capture by waypoints"); the
// waypoint in use is table(now)->q_WO.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "control/pointing/lqr.hpp"
#include "firmware/adcs2/estimation_task.hpp"

namespace adcs::fw {

inline constexpr int kLqrPredictionSteps = 300;  //!< field samples held (≥ LqrConfig::horizon_steps)
inline constexpr int kLqrSamplesPerStep = 4;     //!< field predictions per 1 Hz step

struct LqrScheduleTelemetry {
  std::uint32_t tables = 0;          //!< sweeps completed
  std::uint32_t failures = 0;        //!< preparations abandoned (model fault or sweep refused)
  bool active = false;               //!< a gain covers the last step's time
};

class LqrSchedule {
 public:
  /// InvalidArgument: horizon longer than kLqrPredictionSteps, or refused by lqr_sweep's checks
  /// (nothing changes then). Clears the tables.
  [[nodiscard]] Status configure(const control::pointing::LqrConfig& lc, const math::Vec3f& inertia_B);
  const control::pointing::LqrConfig& config() const { return lc_; }

  /// 1 Hz: swap in the pending table when its start time has come, then advance the
  /// preparation of the next one (field samples or the sweep, about lqr_waypoint(q_BO_est):
  /// q_BO_est is the estimated attitude relative to the orbit frame now).
  void step(TimeUs now_us, const EstimationTask& est, const math::Quatf& q_BO_est);
  /// The gain table covering now_us, or nullptr (no gain: the PD applies).
  const control::pointing::LqrGainTable* table(TimeUs now_us) const;
  const LqrScheduleTelemetry& telemetry() const { return tm_; }
  /// [us] from the first step to the first table's start time.
  std::int64_t lead_us() const;

 private:
  void start(TimeUs t0_us);
  int spare() const { return active_ == 0 ? 1 : 0; }  //!< the table not in use: the pending one
  control::pointing::LqrConfig lc_{};
  math::Vec3f inertia_B_ = math::Vec3f::Ones();
  bool configured_ = false;
  math::Vec3f b_O_T_[kLqrPredictionSteps];
  control::pointing::LqrGainTable tables_[2]{};
  int active_ = -1;           // index of the active table, −1: none yet
  bool preparing_ = false;
  bool pending_ready_ = false;
  int filled_ = 0;            // field samples of the pending table
  TimeUs pending_t0_us_ = 0;
  LqrScheduleTelemetry tm_{};
};

}  // namespace adcs::fw
