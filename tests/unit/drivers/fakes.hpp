// Small fakes of the HAL interfaces for the driver and application tests, including an
// HMC6343-protocol fake on the I2C master (0x45 latches a sample, 6 bytes MSB first after the
// response delay) with fault injection.
#pragma once
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "drivers/magnetometer/hmc6343.hpp"
#include "hal/clock.hpp"
#include "hal/gpio.hpp"
#include "hal/i2c.hpp"
#include "hal/pwm.hpp"

namespace fakes {

class Clock final : public adcs::hal::Clock {
 public:
  adcs::TimeUs now_us() override { return t_us; }
  adcs::TimeUs t_us = 0;
};

struct I2cLog {
  std::uint8_t addr7;
  bool is_write;
  std::vector<std::uint8_t> bytes;
};

/// HMC6343-like device behind a hal::I2cMaster.
class Hmc6343Bus final : public adcs::hal::I2cMaster {
 public:
  using Source = std::function<void(adcs::TimeUs t, std::int16_t counts[3])>;
  Hmc6343Bus(adcs::hal::Clock* clock, Source src) : clock_(clock), src_(std::move(src)) {}

  adcs::Status write(std::uint8_t addr7, const std::uint8_t* data, std::size_t len) override {
    log.push_back({addr7, true, std::vector<std::uint8_t>(data, data + len)});
    if (addr7 != addr || nack_writes || dead) return write_status;
    if (len == 1 && data[0] == adcs::drivers::hmc6343::kPostMag) {
      std::int16_t c[3] = {0, 0, 0};
      const adcs::TimeUs t = clock_ ? clock_->now_us() : 0;
      src_(t, c);
      for (int i = 0; i < 3; ++i) {
        const auto u = static_cast<std::uint16_t>(c[i]);
        resp_[2 * i] = static_cast<std::uint8_t>(u >> 8);
        resp_[2 * i + 1] = static_cast<std::uint8_t>(u & 0xFF);
      }
      ready_us_ = t + delay_us;
      have_ = true;
      ++samples;
      return adcs::Status::Ok;
    }
    return adcs::Status::Io;
  }
  adcs::Status read(std::uint8_t addr7, std::uint8_t* data, std::size_t len) override {
    log.push_back({addr7, false, {}});
    if (addr7 != addr || dead || nack_reads) return read_status;
    const adcs::TimeUs t = clock_ ? clock_->now_us() : 0;
    if (!have_ || t < ready_us_ || len != 6) return adcs::Status::Io;
    for (std::size_t i = 0; i < len; ++i) data[i] = resp_[i];
    return adcs::Status::Ok;
  }
  adcs::Status write_read(std::uint8_t, const std::uint8_t*, std::size_t, std::uint8_t*, std::size_t) override {
    return adcs::Status::Unsupported;  // the HMC6343 protocol needs a delay: never used
  }

  std::uint8_t addr = adcs::drivers::hmc6343::kAddr7;
  bool dead = false;
  bool nack_writes = false;
  bool nack_reads = false;
  adcs::Status write_status = adcs::Status::Io;
  adcs::Status read_status = adcs::Status::Io;
  adcs::TimeUs delay_us = 1000;
  std::uint32_t samples = 0;
  std::vector<I2cLog> log;

 private:
  adcs::hal::Clock* clock_;
  Source src_;
  std::uint8_t resp_[6] = {};
  adcs::TimeUs ready_us_ = 0;
  bool have_ = false;
};

class Pwm final : public adcs::hal::PwmChannel {
 public:
  adcs::Status set_duty(std::uint16_t d) override {
    ++writes;
    if (d > kFullScale) return adcs::Status::InvalidArgument;
    if (fail) return adcs::Status::Io;
    duty_ = d;
    max_seen = d > max_seen ? d : max_seen;
    min_seen = d < min_seen ? d : min_seen;
    return adcs::Status::Ok;
  }
  std::uint16_t duty() const override { return duty_; }
  std::uint16_t duty_ = 5000;
  std::uint16_t max_seen = 5000, min_seen = 5000;
  std::uint32_t writes = 0;
  bool fail = false;
};

class Gpio final : public adcs::hal::GpioPin {
 public:
  void write(bool high) override {
    level = high;
    ++writes;
  }
  bool read() const override { return level; }
  bool level = false;
  std::uint32_t writes = 0;
};

}  // namespace fakes
