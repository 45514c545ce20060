// hal::GpioPin and hal::PwmChannel models that forward every write to a sink (the actuator
// model) together with the writer's board time.
#pragma once
#include <cstdint>
#include <functional>
#include <utility>

#include "hal/gpio.hpp"
#include "hal/pwm.hpp"

namespace adcs::sim {

class SimGpioPin final : public hal::GpioPin {
 public:
  using Sink = std::function<void(bool high)>;
  using Source = std::function<bool()>;
  SimGpioPin() = default;
  SimGpioPin(Sink sink, Source source) : sink_(std::move(sink)), source_(std::move(source)) {}

  void write(bool high) override {
    level_ = high;
    if (sink_) sink_(high);
  }
  /// Reads the line (source, e.g. the shared arbitration line) or the last level written.
  bool read() const override { return source_ ? source_() : level_; }

 private:
  Sink sink_;
  Source source_;
  bool level_ = false;
};

class SimPwmChannel final : public hal::PwmChannel {
 public:
  using Sink = std::function<void(std::uint16_t duty)>;
  SimPwmChannel() = default;
  explicit SimPwmChannel(Sink sink) : sink_(std::move(sink)) {}

  Status set_duty(std::uint16_t duty_per_10k) override {
    if (duty_per_10k > kFullScale) return Status::InvalidArgument;
    duty_ = duty_per_10k;
    if (sink_) sink_(duty_);
    return Status::Ok;
  }
  std::uint16_t duty() const override { return duty_; }

 private:
  Sink sink_;
  std::uint16_t duty_ = kFullScale / 2;  // 50 % = 0 V on the full H-bridge
};

}  // namespace adcs::sim
