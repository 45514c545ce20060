// Actuator arbitration between the two ADCS boards (seed 001 §3.5.2): an I/O line between the
// MCUs. ADCS2 sets it high whenever it uses the actuators; ADCS1 must sense it before using
// them and keep its hands off while it is high.
#pragma once
#include "hal/gpio.hpp"

namespace adcs::drivers {

/// ADCS1 side: reads the line.
class ArbitrationMonitor {
 public:
  explicit ArbitrationMonitor(hal::GpioPin& line) : line_(line) {}
  /// True while ADCS2 holds the actuators (line high).
  bool other_holds() const { return line_.read(); }
  bool actuators_free() const { return !line_.read(); }

 private:
  hal::GpioPin& line_;
};

/// ADCS2 side: drives the line.
class ArbitrationOwner {
 public:
  explicit ArbitrationOwner(hal::GpioPin& line) : line_(line) {}
  /// Raise before the first coil write of a period; lower once the coils are off for good.
  void claim() {
    line_.write(true);
    held_ = true;
  }
  void release() {
    line_.write(false);
    held_ = false;
  }
  bool held() const { return held_; }

 private:
  hal::GpioPin& line_;
  bool held_ = false;
};

}  // namespace adcs::drivers
