// ADCS1 application: low-power detumble-only board (fixed point, Cortex-M0 class).
//   10 Hz control slot: magnetometers (two units, voted) -> Bdot<QB> -> scale<QB> -> H-bridges,
//                       only while the arbitration line is low (ADCS2 not driving, §3.5.2)
//   1 Hz housekeeping:  detumble-done bookkeeping
//   every poll():       H-bridge off edge and the magnetometer request in the window
// Modes arrive with issue F; until then set_detumble_enabled() is the mode flag (default on:
// the detumble scenarios start in DETUMBLE).
#pragma once
#include "control/bdot/num.hpp"
#include "drivers/hbridge/arbitration.hpp"
#include "firmware/common/board_app.hpp"
#include "firmware/common/board_hardware.hpp"
#include "firmware/common/detumble_chain.hpp"
#include "firmware/common/null_hal.hpp"

namespace adcs::fw {

class Adcs1App {
 public:
  using Chain = DetumbleChain<control::bdot::QB>;

  /// Real (or simulated) devices. hw's objects must outlive the application.
  explicit Adcs1App(const BoardHardware& hw);
  /// No devices (QEMU image, skeleton tests): I2C NACKs, coil outputs go nowhere.
  explicit Adcs1App(hal::Clock& clock);

  Status init();
  /// One main-loop pass: actuation edges, magnetometer request, due slots.
  void poll() { poll_at(clock_.now_us()); }
  /// Same with the time already read by the caller (board_main's loop).
  void poll_at(TimeUs now_us);
  void set_detumble_enabled(bool on) { chain_.set_enabled(on); }
  bool detumble_enabled() const { return chain_.enabled(); }

  const AppCounters& counters() const { return core_.counters(); }
  const DetumbleTelemetry& telemetry() const { return chain_.telemetry(); }
  const Chain& detumble() const { return chain_; }
  /// Control periods in which ADCS2 held the arbitration line (coils left alone).
  std::uint32_t arbitration_yields() const { return chain_.hbridge().faults().yielded; }

 private:
  static void control_slot(void* self, TimeUs now_us);
  static void housekeeping_slot(void* self, TimeUs now_us);

  NullBoard null_;  // used only by the clock-only constructor
  hal::Clock& clock_;
  drivers::ArbitrationMonitor arb_;
  Chain chain_;
  BoardApp core_;
};

}  // namespace adcs::fw
