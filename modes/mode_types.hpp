// Operational states of ADCS1/ADCS2 (seed 001 §3.6.1), what each state samples, estimates and
// controls (seed 001 Table 3.11, sensor sets per board from Table H.9), transition causes and
// telecommand rejection reasons. Integer only: this header is used on ADCS1 (Cortex-M0).
#pragma once
#include <cstdint>

namespace adcs::modes {

enum class Board : std::uint8_t { Adcs1 = 1, Adcs2 = 2 };

enum class Mode : std::uint8_t { Off, Idle, Diagnostics, Standby, Test, Detumble, Pointing };
inline constexpr int kModeCount = 7;

/// Sensor sets, as a bit mask in StateActivities::sensors.
enum SensorBits : std::uint8_t {
  kSensMagnetometer = 1U << 0,
  kSensGyro = 1U << 1,
  kSensSun = 1U << 2,
};

/// Table 3.11 column "Attitude estimation". ADCS1 never estimates attitude (Table 3.11 note).
enum class Estimator : std::uint8_t { None, Attitude };

/// Table 3.11 column "Control".
enum class Controller : std::uint8_t {
  None,
  Predetermined,  //!< DIAGNOSTICS: fixed actuator test pattern
  Manual,         //!< TEST: uploaded control sequence (Table H.1 ADCS2_TEST_SEQ)
  Simple,         //!< DETUMBLE: B-dot (§6.5)
  Advanced,       //!< POINTING: attitude controller (§6.6), ADCS2 only
};

struct StateActivities {
  std::uint8_t sensors;  //!< SensorBits sampled in this state (0: no sampling)
  Estimator estimator;
  Controller controller;
};

/// Table 3.11, with the sensor sets of Table H.9 ("Magnetometer active" for ADCS1 STANDBY,
/// "Magnetometer and actuator active" for DETUMBLE on both boards).
constexpr StateActivities activities(Mode m, Board b) {
  const std::uint8_t all = b == Board::Adcs2
                               ? static_cast<std::uint8_t>(kSensMagnetometer | kSensGyro | kSensSun)
                               : static_cast<std::uint8_t>(kSensMagnetometer);
  const Estimator est = b == Board::Adcs2 ? Estimator::Attitude : Estimator::None;
  switch (m) {
    case Mode::Off:
    case Mode::Idle: return {0, Estimator::None, Controller::None};
    case Mode::Diagnostics: return {all, Estimator::None, Controller::Predetermined};
    case Mode::Standby: return {all, est, Controller::None};
    case Mode::Test: return {all, est, Controller::Manual};
    case Mode::Detumble: return {kSensMagnetometer, Estimator::None, Controller::Simple};
    case Mode::Pointing:
      return b == Board::Adcs2 ? StateActivities{all, Estimator::Attitude, Controller::Advanced}
                               : StateActivities{0, Estimator::None, Controller::None};
  }
  return {0, Estimator::None, Controller::None};
}

/// Why a transition (or another machine event) happened.
enum class Cause : std::uint8_t {
  Boot,                  //!< OFF -> DIAGNOSTICS at power-on
  DiagnosticsPassed,     //!< DIAGNOSTICS -> IDLE/DETUMBLE, all units good
  DiagnosticsRecovered,  //!< faults found, supervisor switched to a working set
  DiagnosticsFailed,     //!< faults, no working set: actuator prohibition guard set
  DiagnosticsSkipped,    //!< guard diagnostics = 0 (Table H.2)
  DiagnosticsTimeout,    //!< no result within diag_timeout_ms: treated as passed, flagged
  AutonomousStart,       //!< §6.8 start timer expired -> DETUMBLE
  AutonomousStartBlocked,//!< timer expired but actuators prohibited / reset-storm hold
  ResumeDetumble,        //!< detumbling had started on an earlier boot (§3.6.1 DETUMBLE)
  Telecommand,           //!< accepted ADCS_SET_MODE
  TumblingInTest,        //!< |ω| > omega_hys3 in TEST
  TumblingInPointing,    //!< |ω| > omega_hys2 in POINTING
  Detumbled,             //!< |ω| < omega_hys1 in DETUMBLE (auto_pointing only)
  FaultNoWorkingSet,     //!< FDI: no working sensor/actuator set -> IDLE
  PointingSensorsLost,   //!< FDI: no gyro/sun sensor set -> DETUMBLE
  ResetStorm,            //!< repeated short boots -> safe hold in IDLE
  StormHoldExpired,      //!< stable uptime reached, hold released
  PowerOff,              //!< ADCS_OFF / EPS
  LowPower,              //!< IDLE without commands for idle_low_power_s
  Wake,                  //!< command received in low-power IDLE
  ProhibitionCleared,    //!< ground cleared the actuator prohibition
  DiagnosticsRetry,      //!< IDLE with actuators prohibited and detumbling due: re-check
};

/// Why a telecommand was refused.
enum class Reject : std::uint8_t {
  None,
  WrongState,          //!< Table H.1: command not valid in the present state
  RateAboveThreshold,  //!< ADCS2_POINTING with |ω| >= omega_hys1
  RateUnknown,         //!< ADCS2_POINTING with no valid rate and no detumble-done flag
  ActuatorsProhibited, //!< diagnostics guard (§3.6.1 DIAGNOSTICS)
  NotOnThisBoard,      //!< POINTING on ADCS1 (§3.6.1 POINTING)
  Busy,                //!< DIAGNOSTICS running
  SameState,
};

constexpr const char* to_string(Mode m) {
  switch (m) {
    case Mode::Off: return "OFF";
    case Mode::Idle: return "IDLE";
    case Mode::Diagnostics: return "DIAGNOSTICS";
    case Mode::Standby: return "STANDBY";
    case Mode::Test: return "TEST";
    case Mode::Detumble: return "DETUMBLE";
    case Mode::Pointing: return "POINTING";
  }
  return "?";
}

constexpr const char* to_string(Cause c) {
  switch (c) {
    case Cause::Boot: return "boot";
    case Cause::DiagnosticsPassed: return "diagnostics passed";
    case Cause::DiagnosticsRecovered: return "diagnostics: switched to working set";
    case Cause::DiagnosticsFailed: return "diagnostics failed: actuators prohibited";
    case Cause::DiagnosticsSkipped: return "diagnostics skipped (guard off)";
    case Cause::DiagnosticsTimeout: return "diagnostics timeout";
    case Cause::AutonomousStart: return "autonomous start timer expired";
    case Cause::AutonomousStartBlocked: return "autonomous start blocked";
    case Cause::ResumeDetumble: return "detumbling resumed after reset";
    case Cause::Telecommand: return "telecommand";
    case Cause::TumblingInTest: return "tumbling above omega_hys3 in TEST";
    case Cause::TumblingInPointing: return "tumbling above omega_hys2 in POINTING";
    case Cause::Detumbled: return "rate below omega_hys1";
    case Cause::FaultNoWorkingSet: return "fault: no working set";
    case Cause::PointingSensorsLost: return "fault: pointing sensors lost";
    case Cause::ResetStorm: return "reset storm: safe hold";
    case Cause::StormHoldExpired: return "reset-storm hold expired";
    case Cause::PowerOff: return "power off";
    case Cause::LowPower: return "idle low-power timeout";
    case Cause::Wake: return "wake on command";
    case Cause::ProhibitionCleared: return "actuator prohibition cleared";
    case Cause::DiagnosticsRetry: return "diagnostics retried (detumbling due, actuators prohibited)";
  }
  return "?";
}

constexpr const char* to_string(Reject r) {
  switch (r) {
    case Reject::None: return "accepted";
    case Reject::WrongState: return "wrong state";
    case Reject::RateAboveThreshold: return "angular rate above omega_hys1";
    case Reject::RateUnknown: return "angular rate unknown";
    case Reject::ActuatorsProhibited: return "actuators prohibited by diagnostics";
    case Reject::NotOnThisBoard: return "state not available on this board";
    case Reject::Busy: return "diagnostics running";
    case Reject::SameState: return "already in state";
  }
  return "?";
}

/// Reset cause as read from the MCU's reset controller at boot. Commanded is never read from
/// the hardware: ModeMachine::power_on reports it for a boot whose predecessor recorded a
/// commanded reset in the boot record (ModeMachine::prepare_commanded_reset) and that the
/// hardware did not see as a watchdog or brown-out reset (docs/MODES.md "Reset storm").
enum class ResetCause : std::uint8_t { PowerOn, Brownout, Watchdog, Software, External, Unknown, Commanded };

}  // namespace adcs::modes
