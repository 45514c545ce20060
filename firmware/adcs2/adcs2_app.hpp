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
#pragma once
#include "drivers/hbridge/arbitration.hpp"
#include "firmware/common/board_app.hpp"
#include "firmware/common/board_hardware.hpp"
#include "firmware/common/detumble_chain.hpp"
#include "firmware/common/mode_core.hpp"
#include "firmware/common/null_hal.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "firmware/adcs2/pointing_task.hpp"
#include "firmware/adcs2/sensor_diag.hpp"

namespace adcs::fw {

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
};

}  // namespace adcs::fw
