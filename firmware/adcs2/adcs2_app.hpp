// ADCS2 application: full board (estimation, detumble, pointing; float, Cortex-M4F class).
//   10 Hz control slot: magnetometers (two units, voted) -> Bdot<float> -> scale<float> ->
//                       H-bridges; the arbitration line is raised while detumble drives the
//                       coils and lowered when it stops (ADCS2 has priority, seed 001 §3.5.2)
//   1 Hz estimation:    detumble-done bookkeeping now; estimation (issues B, G) later
//   every poll():       H-bridge off edge and the magnetometer request in the window
// Modes (F): the mode core (firmware/common/mode_core.hpp) decides per period what is sampled,
// estimated and controlled (Table 3.11); ModeHardware::start = Detumble (default) or Boot.
// set_detumble_enabled(false) keeps the coils off whatever the mode (bench flag).
// Pointing (H): in POINTING (controller Advanced) PointingTask computes the dipole at 1 Hz from
// the estimate and the reference point_ref; the control slot drives it through the chain.
// Estimation runs when Table 3.11 says so, and also in DETUMBLE: the omega_hys1 guard of
// the DETUMBLE -> POINTING transition (Table H.1) needs the rate, which only the estimator
// has on ADCS2 (docs/POINTING.md "Firmware").
// Orbit and clock (OrbitInputs, fed by the telecommand target): init() loads the stored
// ADCS_TLE (parameter record kRecTle); set_estimation_config() gives the rest of the
// estimator's set-up; the estimator is configured once it has an orbit and a time reference,
// so a reset keeps the orbit. ADCS_TLE re-initialises SGP4 only, TIME_SYNC the clock only
// (the attitude filter and its biases keep running).
#pragma once
#include "drivers/hbridge/arbitration.hpp"
#include "firmware/common/board_app.hpp"
#include "firmware/common/board_hardware.hpp"
#include "firmware/common/detumble_chain.hpp"
#include "firmware/common/mode_core.hpp"
#include "firmware/common/null_hal.hpp"
#include "firmware/common/orbit_inputs.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "firmware/adcs2/pointing_task.hpp"
#include "firmware/adcs2/sensor_diag.hpp"

namespace adcs::fw {

class Adcs2App;

/// fw::OrbitInputs over an Adcs2App (ADCS_TLE, TIME_SYNC from the telecommand target). A
/// member, not a base: the application stays non-polymorphic for host code built with RTTI
/// and UBSan's vptr checks (see host_sim/node/app_node.hpp). Protected non-virtual base
/// destructor; final, owned by value.
class Adcs2Orbit final : public OrbitInputs {  // NOLINT(cppcoreguidelines-virtual-class-destructor)
 public:
  explicit Adcs2Orbit(Adcs2App& app) : app_(app) {}
  Status install_tle(const est::Tle& tle, const char* line1, const char* line2) override;
  void set_utc(std::uint64_t unix_ms, TimeUs at_us) override;

 private:
  Adcs2App& app_;
};

class Adcs2App {
 public:
  using Chain = DetumbleChain<float>;

  explicit Adcs2App(const BoardHardware& hw, const ModeHardware& mh = {});
  /// No devices (QEMU image, skeleton tests).
  explicit Adcs2App(hal::Clock& clock, const ModeHardware& mh = {});

  Status init();
  /// One main-loop pass: actuation edges, magnetometer request, due slots.
  void poll() { poll_at(clock_.now_us()); }
  /// Same with the time already read by the caller (board_main's loop).
  void poll_at(TimeUs now_us);
  void set_detumble_enabled(bool on);
  bool detumble_enabled() const { return detumble_permit_; }
  ModeCore& modes() { return modes_; }
  const ModeCore& modes() const { return modes_; }

  const AppCounters& counters() const { return core_.counters(); }
  const DetumbleTelemetry& telemetry() const { return chain_.telemetry(); }
  const Chain& detumble() const { return chain_; }
  /// B-dot configuration (default Chain::kBdotConfig); see DetumbleChain::configure.
  [[nodiscard]] Status configure_bdot(const control::bdot::BdotConfig<Chain::Scalar>& c) { return chain_.configure(c); }
  bool arbitration_held() const { return arb_.held(); }
  /// Attitude estimation (issue G): configure() it with the TLE/epoch and the ADC; runs in
  /// the 1 Hz slot (gyro sampled in the 10 Hz slot) once configured.
  EstimationTask& estimation() { return est_; }
  const EstimationTask& estimation() const { return est_; }
  /// The estimator's set-up without the orbit: sensors, tuning, magnet, inertia; with has_time
  /// the time reference base.utc_at_t0 at base.t0_us (else none until TIME_SYNC: board time
  /// restarts at a reset); a default orbit base.tle_line1/2 (may be nullptr; the stored
  /// ADCS_TLE wins). Kept (the lines copied) and applied at once when orbit and time are
  /// known: Ok (also while waiting for them) or the estimator's configure() status.
  [[nodiscard]] Status set_estimation_config(const EstimationConfig& base, hal::Adc* adc, bool has_time);
  /// Line k (1 or 2) of the orbit the estimator uses or will use, "" if none.
  const char* tle_line(int k) const { return k == 1 ? tle_[0] : k == 2 ? tle_[1] : ""; }
  bool tle_from_store() const { return tle_stored_; }
  /// Where ADCS_TLE / TIME_SYNC go (fw::AppTcTarget::set_orbit_inputs). Out of line: host
  /// code only passes the pointer on.
  OrbitInputs& orbit_inputs();
  /// ADCS_TLE (strictly parsed lines): SGP4 re-initialised, the filter kept; or the estimator
  /// configured now if this was the missing piece. Non-Ok: refused, nothing changed.
  [[nodiscard]] Status install_tle(const char* line1, const char* line2);
  /// TIME_SYNC: UTC [ms since 1970] at board time at_us.
  void set_utc(std::uint64_t unix_ms, TimeUs at_us);
  /// Pointing (issue H): configure() its gains/magnet; telemetry(), reference(), dipole().
  PointingTask& pointing() { return point_; }
  const PointingTask& pointing() const { return point_; }
  /// The |ω| given to the mode machine (estimator, or the bench rate when set).
  modes::RateInput rate() const { return bench_rate_.valid ? bench_rate_ : rate_; }
  /// Bench input of a host node without physics (./adcs node --rate-mdps): replaces the
  /// estimator's |ω| for the mode machine while valid.
  void set_bench_rate(const modes::RateInput& w) { bench_rate_ = w; }

 private:
  static void control_slot(void* self, TimeUs now_us);
  static void estimation_slot(void* self, TimeUs now_us);
  void load_stored_tle();
  void copy_tle(const char* line1, const char* line2);
  Status apply_estimation();
  void gyro_and_diagnostics(TimeUs now_us, bool estimating);

  NullBoard null_;
  hal::Clock& clock_;
  drivers::ArbitrationOwner arb_;
  Chain chain_;
  ModeCore modes_;
  BoardApp core_;
  EstimationTask est_;
  PointingTask point_;
  SensorDiag diag_;  //!< DIAGNOSTICS gyro / sun-panel checks (sensor_diag.hpp)
  bool diag_sent_ = false;
  hal::Watchdog* watchdog_;
  bool detumble_permit_ = true;
  modes::RateInput rate_{};  //!< |ω| for the mode machine (estimator, issue G; invalid until then)
  modes::RateInput bench_rate_{};  //!< set_bench_rate (invalid: not used)
  Adcs2Orbit orbit_{*this};
  EstimationConfig est_base_{};    //!< set_estimation_config (orbit lines not kept: tle_)
  hal::Adc* est_adc_ = nullptr;
  bool est_base_set_ = false;
  bool est_time_ = false;          //!< est_base_ holds a time reference
  char tle_[2][modes::kTleLineChars + 1]{};  //!< orbit lines, NUL-terminated
  bool tle_ok_ = false;            //!< tle_ holds a TLE that parsed and initialised SGP4
  bool tle_stored_ = false;        //!< it came from the parameter store (ADCS_TLE)
};

}  // namespace adcs::fw
