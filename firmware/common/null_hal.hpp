// Null HAL devices for an image without peripherals (the QEMU machines have no magnetometer
// or coils) and for the clock-only application constructor: the I2C master NACKs every
// transfer (Status::Io, so the application counts sensor faults and commands zero dipole),
// PWM channels and GPIO pins accept writes and read back what was written (a GPIO reads low
// before any write: the arbitration line is free).
#pragma once
#include <cstdint>

#include "firmware/common/board_hardware.hpp"

namespace adcs::fw {

class NackI2cMaster final : public hal::I2cMaster {  // NOLINT(cppcoreguidelines-virtual-class-destructor): final, static storage, never deleted via the base
 public:
  Status write(std::uint8_t, const std::uint8_t*, std::size_t) override { return Status::Io; }
  Status read(std::uint8_t, std::uint8_t*, std::size_t) override { return Status::Io; }
  Status write_read(std::uint8_t, const std::uint8_t*, std::size_t, std::uint8_t*, std::size_t) override {
    return Status::Io;
  }
};

class LatchPwm final : public hal::PwmChannel {  // NOLINT(cppcoreguidelines-virtual-class-destructor): final, static storage, never deleted via the base
 public:
  Status set_duty(std::uint16_t d) override {
    if (d > kFullScale) {
      return Status::InvalidArgument;
    }
    duty_ = d;
    return Status::Ok;
  }
  std::uint16_t duty() const override { return duty_; }

 private:
  std::uint16_t duty_ = kFullScale / 2;
};

class LatchGpio final : public hal::GpioPin {  // NOLINT(cppcoreguidelines-virtual-class-destructor): final, static storage, never deleted via the base
 public:
  void write(bool high) override { level_ = high; }
  bool read() const override { return level_; }

 private:
  bool level_ = false;
};

/// A complete set of null devices and the BoardHardware that points at them.
struct NullBoard {
  NackI2cMaster i2c[kMagUnits];
  LatchPwm pwm[drivers::kCoilAxes];
  LatchGpio enable[drivers::kCoilDrivers];
  LatchGpio arbitration;

  BoardHardware hardware(hal::Clock& clock) {
    BoardHardware hw{clock, arbitration};
    for (int i = 0; i < kMagUnits; ++i) {
      hw.mag_bus[i] = &i2c[i];
    }
    for (int i = 0; i < drivers::kCoilAxes; ++i) {
      hw.coils.pwm[i] = &pwm[i];
    }
    for (int i = 0; i < drivers::kCoilDrivers; ++i) {
      hw.coils.enable[i] = &enable[i];
    }
    return hw;
  }
};

}  // namespace adcs::fw
