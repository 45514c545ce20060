// ADCS mode machine (seed 001 §3.6.1, Figure 3.5, Table 3.11, Table H.1; requirement §6.8).
//
// Pure logic, integer only (runs on ADCS1, Cortex-M0): time in ms since this boot, angular rate
// as |ω| in milli-degrees per second. The firmware calls, per board:
//   at boot:   power_on(t_ms, reset_cause, persisted ModePersist)
//   each cycle step(StepInput) — time, rate, detumble-done flag, diagnostics result, FDI faults
//   on TC:     request(t_ms, target) / request_diagnostics / request_clear_prohibition
//   then:      if (persist_due()) { store persist(); persist_written(); }   (parameter store)
//              drain events() into the log / telemetry.
//   act on:    mode(), activities(), actuators_allowed(), low_power().
//
// Autonomous start (§6.8): detumbling starts when the powered time counted since the first
// power-on after deployment reaches start_delay_s (parameter, 30..45 min). The elapsed time is
// persisted every persist_period_s, so a reset loses at most one period plus the unpowered
// time; the default 35 min leaves 10 min of margin for that. Once detumbling has started the
// flag detumble_started is persisted and every later boot goes DIAGNOSTICS -> DETUMBLE (§3.6.1
// DETUMBLE: "When the ADCS is started, it automatically enters this state").
//
// Reset storm (§6.7, project policy): a boot whose predecessor ran less than
// storm_min_uptime_s counts as a short boot unless the predecessor ended commanded (power_off,
// or an authenticated reboot/shutdown recorded with prepare_commanded_reset() before the reset,
// and the hardware then reported neither a watchdog nor a brown-out reset); after storm_resets
// consecutive short boots the machine holds IDLE with actuators off until it has been up
// storm_hold_s, or ground commands a mode. A commanded reset clears the streak (ground acted).
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "modes/event_queue.hpp"
#include "modes/mode_types.hpp"

namespace adcs::modes {

struct ModeConfig {
  Board board = Board::Adcs2;
  bool diagnostics_enabled = true;         //!< Table H.2 `diagnostics` guard
  std::int32_t omega_hys1_mdps = 300;      //!< [mdeg/s] DETUMBLE -> POINTING below (§6.5.1 0.30 deg/s)
  std::int32_t omega_hys2_mdps = 1000;     //!< [mdeg/s] POINTING -> DETUMBLE above (> 0.72 deg/s slew, §6.6.2)
  std::int32_t omega_hys3_mdps = 2000;     //!< [mdeg/s] TEST -> DETUMBLE above
  std::uint32_t tumble_confirm_ms = 2000;  //!< [ms] rate must stay above hys2/hys3 this long
  bool auto_pointing = false;              //!< DETUMBLE -> POINTING without a telecommand
  std::uint32_t pointing_dwell_ms = 60000; //!< [ms] rate below hys1 this long (auto_pointing)
  std::uint32_t start_delay_s = 35U * 60U; //!< [s] §6.8 autonomous start, within [1800, 2700]
  std::uint32_t persist_period_s = 10;     //!< [s] boot-timer persistence period
  std::uint32_t idle_low_power_s = 600;    //!< [s] IDLE without commands -> low power
  std::uint32_t diag_timeout_ms = 20000;   //!< [ms] DIAGNOSTICS result deadline
  std::uint8_t storm_resets = 3;           //!< consecutive short boots that make a storm
  std::uint32_t storm_min_uptime_s = 300;  //!< [s] a boot shorter than this is "short"
  std::uint32_t storm_hold_s = 3600;       //!< [s] uptime after which a storm hold is released
};

/// Ok, or InvalidArgument/OutOfRange naming no field (checks: hys1 < hys2, hys1 < hys3,
/// start delay within §6.8's 30..45 min, non-zero periods).
[[nodiscard]] Status validate(const ModeConfig& c);

/// What the firmware must persist (parameter store) and hand back at the next power_on.
struct ModePersist {
  std::uint32_t boot_elapsed_s = 0;   //!< [s] powered time towards the §6.8 start (saturates)
  std::uint8_t detumble_started = 0;  //!< 1 once detumbling has started (never cleared in flight)
  std::uint16_t boot_count = 0;       //!< power-ons since deployment (incremented by power_on)
  std::uint8_t last_reset_cause = 0;  //!< ResetCause of the present boot
  std::uint32_t last_uptime_s = 0;    //!< [s] uptime of this boot, saturated at storm_min_uptime_s
  std::uint8_t short_boot_streak = 0; //!< consecutive short boots (reset-storm counter)
  std::uint8_t commanded_reset = 0;   //!< 1: a commanded reset was recorded before it happened (consumed by power_on)
};

enum class DiagResult : std::uint8_t {
  Pending,             //!< still running
  Pass,                //!< all units good
  Recovered,           //!< faults, supervisor switched to a working set
  FailNoWorkingSet,    //!< faults, no working set: actuators prohibited except in TEST
};

/// FDI fault flags (modes/fdi.hpp sets them), bit mask in StepInput::faults.
enum FaultBits : std::uint8_t {
  kFaultNoMagnetometer = 1U << 0,    //!< no working magnetometer
  kFaultNoActuators = 1U << 1,       //!< no working coil set
  kFaultNoPointingSensors = 1U << 2, //!< no working gyro / sun sensor set (ADCS2)
};

struct RateInput {
  std::int32_t omega_mdps = 0;  //!< [mdeg/s] |ω_BN_B|
  bool valid = false;
};

struct StepInput {
  std::uint64_t t_ms = 0;        //!< [ms] since this boot (monotonic)
  RateInput rate;                //!< gyro / rate EKF (ADCS2) — invalid on ADCS1
  bool detumble_done = false;    //!< B-dot detumble detector (control/bdot), ADCS1 rate proxy
  DiagResult diag = DiagResult::Pending;  //!< read in DIAGNOSTICS only
  std::uint8_t faults = 0;       //!< FaultBits
};

struct Event {
  std::uint64_t t_ms = 0;  //!< [ms] since boot
  Mode from = Mode::Off;
  Mode to = Mode::Off;     //!< == from for non-transition events
  Cause cause = Cause::Boot;
  Reject reject = Reject::None;  //!< set for rejected telecommands
  bool command = false;          //!< true: telecommand result (accepted or rejected)
};

struct CommandResult {
  bool accepted = false;
  Reject reason = Reject::None;
};

class ModeMachine {
 public:
  static constexpr std::size_t kEventCapacity = 16;
  using Events = EventQueue<Event, kEventCapacity>;

  explicit ModeMachine(const ModeConfig& cfg) : cfg_(cfg) {}
  /// Replaces the configuration; call before power_on (the firmware loads it from the store).
  void configure(const ModeConfig& cfg) { cfg_ = cfg; }

  void power_on(std::uint64_t t_ms, ResetCause cause, const ModePersist& stored);
  void power_off(std::uint64_t t_ms);
  /// An authenticated reboot/shutdown is about to reset the MCU: records it in the boot record
  /// (persist_due(); the firmware writes it before resetting) with the §6.8 elapsed time, so
  /// the next power_on reports ResetCause::Commanded and does not count a short boot.
  void prepare_commanded_reset(std::uint64_t t_ms);
  void step(const StepInput& in);

  /// ADCS2_IDLE / _DETUMBLE / _STANDBY / _TEST / _POINTING (Table H.1). `rate`/`detumble_done`
  /// are the latest ones given to step().
  CommandResult request(std::uint64_t t_ms, Mode target);
  /// Re-run DIAGNOSTICS (from any powered state except DIAGNOSTICS).
  CommandResult request_diagnostics(std::uint64_t t_ms);
  /// Autonomous re-run of DIAGNOSTICS (firmware policy, firmware/common/mode_core.hpp): only
  /// from IDLE while the actuators are prohibited; false (nothing happens) otherwise.
  bool retry_diagnostics(std::uint64_t t_ms);
  /// Ground override of the diagnostics actuator guard (like Table H.1 ADCS2_EN_DRIVER).
  CommandResult request_clear_prohibition(std::uint64_t t_ms);

  Mode mode() const { return mode_; }
  StateActivities activities() const { return modes::activities(mode_, cfg_.board); }
  /// Coils may be driven: DIAGNOSTICS (predetermined), TEST, DETUMBLE, POINTING, and not
  /// prohibited (the prohibition does not apply in TEST, §3.6.1 DIAGNOSTICS).
  bool actuators_allowed() const;
  bool actuators_prohibited() const { return prohibited_; }
  bool low_power() const { return low_power_; }
  bool storm_hold() const { return storm_hold_; }
  bool detumble_started() const { return p_.detumble_started != 0; }
  /// Detumbling is due (started before, or the §6.8 timer expired) but cannot run (prohibited
  /// or reset-storm hold): the state in which the firmware may retry DIAGNOSTICS.
  bool detumble_due(std::uint64_t t_ms) const;
  const ModeConfig& config() const { return cfg_; }

  const ModePersist& persist() const { return p_; }
  bool persist_due() const { return persist_due_; }
  void persist_written() { persist_due_ = false; }

  Events& events() { return events_; }

 private:
  void enter(std::uint64_t t_ms, Mode to, Cause c);
  void reject_event(std::uint64_t t_ms, Mode target, Reject r);
  void step_diagnostics(const StepInput& in);
  void after_diagnostics(std::uint64_t t_ms, Cause c);
  void step_timer(std::uint64_t t_ms);
  void step_rates(const StepInput& in);
  void step_idle(std::uint64_t t_ms);
  bool fault_checks(const StepInput& in);
  std::uint32_t uptime_s(std::uint64_t t_ms) const;

  ModeConfig cfg_;
  ModePersist p_{};
  Mode mode_ = Mode::Off;
  std::uint64_t mode_t_ms_ = 0;     //!< [ms] entry time of the present mode
  std::uint64_t boot_t_ms_ = 0;     //!< [ms] power_on time
  std::uint32_t elapsed_at_boot_s_ = 0;
  std::uint64_t last_cmd_t_ms_ = 0;
  std::uint64_t above_since_ms_ = 0;
  std::uint64_t below_since_ms_ = 0;
  bool above_ = false;
  bool below_ = false;
  RateInput rate_{};
  bool detumble_done_ = false;
  bool prohibited_ = false;
  bool low_power_ = false;
  bool storm_hold_ = false;
  bool blocked_reported_ = false;
  bool persist_due_ = false;
  Events events_{};
};

}  // namespace adcs::modes
