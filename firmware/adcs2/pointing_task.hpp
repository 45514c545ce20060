// ADCS2 pointing task (issue H, docs/POINTING.md "Firmware"), run from Adcs2App:
//   1 Hz (estimation slot, after EstimationTask::step): reference selected by the config
//        parameter point_ref (Table H.2 ADCS2_POINT_REF: 1 Nuuk, 2 Aalborg = ground-station
//        tracking at ref_lat/ref_lon with a 10° mask, 3 Earth centre = nadir / orbit frame,
//        4 Sun, 5/6 the user slots ref_q15 as inertial holds, 7 the slew: from the attitude
//        at entry, ramped to 0.75°/s in 120 s about the orbit normal, control/pointing/
//        slew.hpp), re-read every step so a POINT_REF / parameter telecommand takes effect
//        within a second; the projected-PD law (control/pointing/controller.hpp) on the
//        estimate q_BN, omega_BN_B, the measured field (minus the estimated magnetometer bias)
//        and the onboard orbit → coil dipole. With the LQR law (configure_lqr, the default)
//        the nadir reference (3) uses the time-varying LQR (control/pointing/lqr.hpp) whenever
//        LqrSchedule has a gain for now and the error is below its handover angle, the PD
//        otherwise. The slew (7) uses the pass PD (PointingConfig::tracking()), and so do the
//        ground-station refs (1, 2): above the mask on the site's reference; below it, from the
//        pre-pass elevation (−30°) on the same line of sight, so the body has turned before
//        AOS; further below, nadir (as reference 3). reference() stays the masked one
//        (undefined below the mask), which the pass metrics score.
//   10 Hz (control slot): the app hands dipole() to the detumble chain's scaling / PWM /
//        measurement-window path (DetumbleChain::set_external_dipole) while in POINTING.
// Invalid estimate, orbit, field or reference: dipole invalid (the chain drives zero) and
// telemetry().state says why. Rate growth: the app feeds |omega| to the mode machine, whose
// omega_hys2 guard (modes/mode_machine.cpp step_rates) leaves POINTING for DETUMBLE.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "control/pointing/controller.hpp"
#include "control/pointing/ground_station.hpp"
#include "control/pointing/lqr.hpp"
#include "control/pointing/reference.hpp"
#include "control/pointing/slew.hpp"
#include "control/pointing/sun_pointing.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "firmware/adcs2/lqr_schedule.hpp"
#include "firmware/common/detumble_chain.hpp"
#include "modes/adcs_params.hpp"

namespace adcs::fw {

/// Why the pointing task commands (or does not command) a dipole (telemetry).
enum class PointState : std::uint8_t {
  Inactive = 0,  //!< not in POINTING
  NoEstimate,    //!< attitude estimate invalid (UKF not running)
  NoOrbit,       //!< onboard orbit / time models invalid (no TLE, SGP4 error)
  NoReference,   //!< reference undefined (site below the mask, Sun unknown, bad q slot, bad id)
  NoField,       //!< no usable field (|b| below b_min)
  Active,        //!< dipole commanded
};

/// Law of the last step (telemetry).
enum class PointLaw : std::uint8_t {
  None = 0,  //!< no command
  Pd,        //!< the projected PD (PointingConfig of configure())
  Lqr,       //!< the time-varying nadir LQR (below its handover)
  Track,     //!< the pass PD (configure_tracking()): ground-station line of sight, slew
  Nadir,     //!< internal: nadir, LQR or PD decided by the gain schedule
};

/// Ground-station refs (1, 2): where in the pass the task is (telemetry).
enum class PassPhase : std::uint8_t {
  None = 0,  //!< not a ground-station reference
  Between,   //!< site below the pre-pass elevation: nadir
  PrePass,   //!< below the mask, above the pre-pass elevation: line of sight before AOS
  Pass,      //!< above the mask: tracking (the reference() is valid)
};

struct PointingTelemetry {
  PointState state = PointState::Inactive;
  std::uint8_t point_ref = 0;              //!< reference id used in the last step
  float error_rad = 0.0F;                  //!< [rad] estimated pointing error (estimate vs reference)
  float elevation_rad = 0.0F;              //!< [rad] ground-station refs: elevation of the satellite
  std::uint8_t saturated_axes = 0;         //!< bit i: coil axis i at its limit
  PointLaw law = PointLaw::None;            //!< law of the last dipole
  PassPhase pass = PassPhase::None;        //!< ground-station refs: phase of the pass
  std::uint32_t steps = 0, active_steps = 0;
};

class PointingTask {
 public:
  PointingTask();
  /// Controller gains, inertia, magnet and limits (default PointingConfig::designed()).
  [[nodiscard]] Status configure(const control::pointing::PointingConfig& cfg);
  const control::pointing::PointingConfig& config() const { return cfg_; }
  /// Ground-station pass law (default PointingConfig::tracking()).
  [[nodiscard]] Status configure_tracking(const control::pointing::PointingConfig& cfg);
  /// Nadir law: enabled = time-varying LQR with lc (default LqrConfig::designed()), otherwise
  /// the PD alone. InvalidArgument (nothing changes): lc refused by LqrSchedule::configure.
  [[nodiscard]] Status configure_lqr(const control::pointing::LqrConfig& lc, bool enabled);
  bool lqr_enabled() const { return lqr_enabled_; }
  const LqrSchedule& lqr_schedule() const { return lqr_; }

  /// 1 Hz: active = the mode decision's controller is Advanced (POINTING) and the coils may
  /// be driven. Reads the reference id and sites from params each call.
  void step(TimeUs now_us, bool active, const modes::ConfigParams& params, const EstimationTask& est,
            const DetumbleTelemetry& mag);

  /// Coil dipole [A m²] (on-time value, within m_max); valid=false: drive zero.
  const Stamped<control::pointing::Vec3f>& dipole() const { return out_.m_B; }
  /// The reference of the last step (q_RN, omega_RN_R, validity) — simulator metrics.
  const control::pointing::StampedReference& reference() const { return ref_; }
  const control::pointing::PointingOutput& output() const { return out_; }
  const PointingTelemetry& telemetry() const { return tm_; }
  /// The last step followed nadir with the nadir law (ref 3, or a ground-station ref between
  /// passes): the estimator's rate process noise follows it (EstimationTask::set_rate_noise).
  bool nadir_law() const { return nadir_law_; }
  /// The nadir hold has settled: the nadir law has run since its estimated error was last above
  /// kHoldExitRad, and the error was below kHoldEnterRad in kHoldSteps of those steps
  /// (docs/POINTING.md "Session 12"). Any other step (not nadir, no command) starts it again.
  bool nadir_held() const { return hold_steps_ >= kHoldSteps; }
  static constexpr float kHoldEnterRad = 0.1396F;  //!< 8°
  static constexpr float kHoldExitRad = 0.2618F;   //!< 15°
  static constexpr std::uint16_t kHoldSteps = 600;  //!< 10 min at 1 Hz

 private:
  control::pointing::StampedReference select(std::uint8_t id, const modes::ConfigParams& p,
                                             const control::pointing::NavInput& nav);
  void update_sites(const modes::ConfigParams& p);
  control::pointing::PointingIntegral integ_{};
  std::uint8_t integ_ref_ = 0;

  control::pointing::PointingConfig cfg_{};
  control::pointing::PointingConfig cfg_track_{};
  LqrSchedule lqr_{};
  bool lqr_enabled_ = true;
  control::pointing::GroundStationReference site_[2]{};
  std::int32_t site_lat_e7_[2] = {0, 0}, site_lon_e7_[2] = {0, 0};
  bool site_ok_[2] = {false, false};
  control::pointing::SunPointingReference sun_{};
  control::pointing::SlewStart slew_{};  //!< ref 7: latched at the first step in POINTING
  control::pointing::StampedReference ref_{};
  control::pointing::PointingOutput out_{};
  PointingTelemetry tm_{};
  bool nadir_law_ = false;
  std::uint16_t hold_steps_ = 0;  //!< nadir_held(): steps below kHoldEnterRad
};

}  // namespace adcs::fw
