// Magnetorquer H-bridge driver (seed 001 §3.4.3, App. H Table H.2): three PWM signals (one per
// axis, shared by the drivers of that axis) and nine driver enables (driver d = 1..9, bit
// d − 1 of the mask; 1–3 air-core set A, 4–6 set B, 7–9 iron core, docs/BDOT.md).
// Duty in 1/10000 (hal::PwmChannel): 5000 = 0 V on the full bridge.
//
// Period timing (board time, us), relative to the actuation start t_a = the apply() time:
//
//   [t_a, t_a + on_time)                               coils driven (88 % air core)
//   [t_a + on_time, t_a + measure_start)               enables low, duty 50 %: discharge
//   [t_a + measure_start, + measure_window)            magnetometer window (coils quiet)
//   t_a + period                                       next apply()
//
// There is no timer interrupt in this driver: service(now) performs the edges when it is
// called (the board's main loop calls it every pass; under host_sim the runner must advance
// the board clock in steps well below the 11.67 ms window, e.g. 1 ms, and poll at each).
// window() exposes the absolute edge times so a simulator can also apply them itself.
// Safety: duties are clamped to duty_mid ± duty_max_delta (the coil voltage limit, ±1.25 V),
// the mask to the nine drivers; "not allowed" (arbitration held by the other board) switches
// everything off at once and keeps it off.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "hal/gpio.hpp"
#include "hal/pwm.hpp"

namespace adcs::drivers {

inline constexpr int kCoilAxes = 3;
inline constexpr int kCoilDrivers = 9;
inline constexpr std::uint16_t kAllDriversMask = 0x01FF;

/// The coil outputs of one board (pointers: arrays of interface references).
struct CoilOutputs {
  hal::PwmChannel* pwm[kCoilAxes] = {nullptr, nullptr, nullptr};  //!< x, y, z
  hal::GpioPin* enable[kCoilDrivers] = {};                          //!< drivers 1..9
};

struct HbridgeConfig {
  std::uint16_t duty_mid = 5000;        //!< [1/10000] 0 V
  std::uint16_t duty_max_delta = 1250;  //!< [1/10000] ±1.25 V at 1000 per V (§3.4.3, §7.3)
  std::uint32_t min_period_us = 10000;  //!< [us] shortest accepted period
};

/// What the driver applies: control/bdot's CoilCommand carries exactly these fields.
struct CoilDrive {
  std::uint16_t duty_per_10k[kCoilAxes] = {5000, 5000, 5000};  //!< [1/10000] x, y, z
  std::uint16_t driver_enable_mask = 0;  //!< bit d − 1: driver d enabled during the on-time
  std::uint32_t period_us = 100000;      //!< [us]
  std::uint32_t on_time_us = 0;          //!< [us] from the apply time
  std::uint32_t measure_start_us = 0;    //!< [us] from the apply time
  std::uint32_t measure_window_us = 0;   //!< [us]
};

/// Any command type with CoilDrive's field names (control::bdot::CoilCommand) -> CoilDrive.
template <class Cmd>
constexpr CoilDrive to_drive(const Cmd& c) {
  CoilDrive d{};
  for (int i = 0; i < kCoilAxes; ++i) {
    d.duty_per_10k[i] = c.duty_per_10k[i];
  }
  d.driver_enable_mask = c.driver_enable_mask;
  d.period_us = c.period_us;
  d.on_time_us = c.on_time_us;
  d.measure_start_us = c.measure_start_us;
  d.measure_window_us = c.measure_window_us;
  return d;
}

/// Absolute edge times of the current period [us, board time].
struct ActuationWindow {
  TimeUs t_on_us = 0;             //!< actuation start (apply time)
  TimeUs t_off_us = 0;            //!< coils switched off
  TimeUs t_measure_us = 0;        //!< magnetometer window start
  TimeUs t_measure_end_us = 0;    //!< magnetometer window end
  TimeUs t_next_us = 0;           //!< next period
  std::uint16_t enable_mask = 0;  //!< drivers enabled in [t_on, t_off)
  std::uint16_t duty_per_10k[kCoilAxes] = {5000, 5000, 5000};
  bool valid = false;             //!< false before the first apply()
};

struct HbridgeFaults {
  std::uint32_t applies = 0;
  std::uint32_t clamped = 0;        //!< duties clamped to the coil limit
  std::uint32_t bad_mask = 0;       //!< enable bits beyond driver 9 dropped
  std::uint32_t bad_timing = 0;     //!< inconsistent timing: coils kept off this period
  std::uint32_t pwm_errors = 0;     //!< set_duty() failures
  std::uint32_t yielded = 0;        //!< apply() while not allowed (arbitration)
  std::uint32_t preempted = 0;      //!< switched off early because the permission went away
  std::uint32_t windows_missed = 0; //!< measurement window passed without a request
};

class HbridgeDriver {
 public:
  HbridgeDriver(const CoilOutputs& out, const HbridgeConfig& cfg = {}) : out_(out), cfg_(cfg) {}

  /// Switches everything off (duty mid, enables low). Call once at start-up.
  void init();
  /// Starts a period at now_us with drive d. allowed = false (the other board holds the
  /// arbitration line, or detumble is off): coils stay off, the timing is still set up so the
  /// measurement window keeps its place.
  void apply(const CoilDrive& d, TimeUs now_us, bool allowed);
  /// Performs the off edge when due (or at once if !allowed). Returns true exactly once per
  /// period when now is inside the measurement window with the coils off: sample then.
  bool service(TimeUs now_us, bool allowed);
  /// Everything off now (safe state).
  void off();

  bool driving() const { return driving_; }
  const ActuationWindow& window() const { return win_; }
  const HbridgeFaults& faults() const { return faults_; }

 private:
  std::uint16_t clamp_duty(std::uint16_t d);
  void write_duties(const std::uint16_t duty[kCoilAxes]);
  void write_enables(std::uint16_t mask);

  CoilOutputs out_;
  HbridgeConfig cfg_;
  ActuationWindow win_{};
  HbridgeFaults faults_{};
  bool driving_ = false;
  bool measured_ = true;
};

}  // namespace adcs::drivers
