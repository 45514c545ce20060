#include "host_sim/devices/hmc6343.hpp"

#include <cmath>
#include <utility>

namespace adcs::sim {

namespace {
std::int16_t tenths(double v) { return static_cast<std::int16_t>(std::lround(v * 10.0)); }
}  // namespace

Hmc6343Device::Hmc6343Device(MagnetometerModel model, FieldSource field, const SimClock* clock)
    : model_(std::move(model)), field_(std::move(field)), clock_(clock) {
  eeprom_[0x00] = static_cast<std::uint8_t>(hmc6343::kAddr7 << 1);  // slave address (8-bit form)
  eeprom_[0x04] = 0x11;  // OM1: level orientation, run mode
  eeprom_[0x05] = 0x01;  // OM2: 5 Hz (10 Hz when set to 0x02)
}

void Hmc6343Device::respond(const std::int16_t v[3]) {
  for (int i = 0; i < 3; ++i) {
    const auto u = static_cast<std::uint16_t>(v[i]);
    resp_[static_cast<std::size_t>(2 * i)] = static_cast<std::uint8_t>(u >> 8);
    resp_[static_cast<std::size_t>(2 * i + 1)] = static_cast<std::uint8_t>(u & 0xFF);
  }
  resp_len_ = 6;
}

void Hmc6343Device::post_mag(double t_s) {
  if (mode_ == Mode::kRun) {
    model_.measure_counts(field_(t_s), last_mag_);
    ++samples_;
  }
}

bool Hmc6343Device::on_write(const std::uint8_t* data, std::size_t len) {
  if (failed_ || len == 0) return false;
  const std::uint8_t cmd = data[0];
  if (mode_ == Mode::kSleep && cmd != hmc6343::kExitSleep) return false;
  const TimeUs now = clock_ != nullptr ? clock_->time_us() : 0;
  const double t_s = static_cast<double>(now) * 1e-6;
  resp_len_ = 0;
  ready_us_ = now + delay_us_;
  switch (cmd) {
    case hmc6343::kPostAccel: {
      const std::int16_t z[3] = {0, 0, 0};
      respond(z);
      return true;
    }
    case hmc6343::kPostMag:
      post_mag(t_s);
      respond(last_mag_);
      return true;
    case hmc6343::kPostHeading: {
      post_mag(t_s);
      double h = std::atan2(-static_cast<double>(last_mag_[1]), static_cast<double>(last_mag_[0])) * 180.0 / math::kPi<double>;
      if (h < 0.0) h += 360.0;
      const std::int16_t v[3] = {tenths(h), 0, 0};
      respond(v);
      return true;
    }
    case hmc6343::kPostTilt: {
      const std::int16_t v[3] = {0, 0, tenths(temp_C_)};
      respond(v);
      return true;
    }
    case hmc6343::kPostOpMode1:
      resp_[0] = eeprom_[0x04];
      resp_len_ = 1;
      return true;
    case hmc6343::kRunMode: mode_ = Mode::kRun; return true;
    case hmc6343::kStandbyMode: mode_ = Mode::kStandby; return true;
    case hmc6343::kSleep: mode_ = Mode::kSleep; return true;
    case hmc6343::kExitSleep: mode_ = Mode::kStandby; return true;
    case hmc6343::kReset: mode_ = Mode::kRun; return true;
    case hmc6343::kEepromRead:
      if (len < 2) return false;
      resp_[0] = eeprom_[data[1]];
      resp_len_ = 1;
      return true;
    case hmc6343::kEepromWrite:
      if (len < 3) return false;
      eeprom_[data[1]] = data[2];
      return true;
    default: return false;  // unknown command: NACK
  }
}

bool Hmc6343Device::on_read(std::uint8_t* data, std::size_t len) {
  if (failed_ || mode_ == Mode::kSleep) return false;
  const TimeUs now = clock_ != nullptr ? clock_->time_us() : 0;
  if (delay_us_ > 0 && now < ready_us_) return false;  // response not ready
  if (len > resp_len_) return false;
  for (std::size_t i = 0; i < len; ++i) data[i] = resp_[i];
  return true;
}

}  // namespace adcs::sim
