// ADCS1 application: low-power detumble-only board (fixed point, Cortex-M0 class).
//   10 Hz control slot: magnetometers (two units, voted) -> Bdot<QB> -> scale<QB> -> H-bridges,
//                       only while the arbitration line is low (ADCS2 not driving, §3.5.2)
//   1 Hz housekeeping:  detumble-done bookkeeping, parameter-store scrubbing
//   every poll():       H-bridge off edge and the magnetometer request in the window
// Modes (issue F): the mode core (firmware/common/mode_core.hpp) decides per period what is
// sampled and controlled (Table 3.11). ModeHardware::start = Detumble (the default: bench and
// detumble scenarios) is in DETUMBLE from the first period; Boot is the flight cold boot.
// set_detumble_enabled(false) additionally keeps the coils off whatever the mode (bench flag).
#pragma once
#include "control/bdot/num.hpp"
#include "drivers/hbridge/arbitration.hpp"
#include "firmware/common/board_app.hpp"
#include "firmware/common/board_hardware.hpp"
#include "firmware/common/detumble_chain.hpp"
#include "firmware/common/mode_core.hpp"
#include "firmware/common/null_hal.hpp"

namespace adcs::fw {

class Adcs1App {
 public:
  using Chain = DetumbleChain<control::bdot::QB>;

  /// Real (or simulated) devices. hw's objects must outlive the application.
  explicit Adcs1App(const BoardHardware& hw, const ModeHardware& mh = {});
  /// No devices (QEMU image, skeleton tests): I2C NACKs, coil outputs go nowhere.
  explicit Adcs1App(hal::Clock& clock, const ModeHardware& mh = {});

  Status init();
  /// One main-loop pass: actuation edges, magnetometer request, due slots.
  void poll() { poll_at(clock_.now_us()); }
  /// Same with the time already read by the caller (board_main's loop).
  void poll_at(TimeUs now_us);
  void set_detumble_enabled(bool on) { detumble_permit_ = on; }
  bool detumble_enabled() const { return detumble_permit_; }
  ModeCore& modes() { return modes_; }
  const ModeCore& modes() const { return modes_; }

  const AppCounters& counters() const { return core_.counters(); }
  const DetumbleTelemetry& telemetry() const { return chain_.telemetry(); }
  const Chain& detumble() const { return chain_; }
  /// B-dot configuration (default Chain::kBdotConfig); see DetumbleChain::configure.
  [[nodiscard]] Status configure_bdot(const control::bdot::BdotConfig<Chain::Scalar>& c) { return chain_.configure(c); }
  /// Control periods in which ADCS2 held the arbitration line (coils left alone).
  std::uint32_t arbitration_yields() const { return chain_.hbridge().faults().yielded; }

 private:
  static void control_slot(void* self, TimeUs now_us);
  static void housekeeping_slot(void* self, TimeUs now_us);

  NullBoard null_;  // used only by the clock-only constructor
  hal::Clock& clock_;
  drivers::ArbitrationMonitor arb_;
  Chain chain_;
  ModeCore modes_;
  BoardApp core_;
  hal::Watchdog* watchdog_;
  bool detumble_permit_ = true;
};

}  // namespace adcs::fw
