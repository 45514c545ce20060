#include "drivers/magnetometer/hmc6343.hpp"

#include <cstddef>

namespace adcs::drivers {

void Hmc6343::count_status(Status s) {
  if (s == Status::Timeout) {
    ++faults_.timeouts;
  } else {
    ++faults_.io;  // NACK, bus error, anything else the HAL reports
  }
}

Status Hmc6343::request(TimeUs now_us) {
  pending_ = false;
  if (bus_ == nullptr) {
    return Status::NotReady;
  }
  const std::uint8_t cmd = hmc6343::kPostMag;
  const Status s = bus_->write(cfg_.addr7, &cmd, 1);
  if (!ok(s)) {
    count_status(s);
    return s;
  }
  pending_ = true;
  t_req_us_ = now_us;
  return Status::Ok;
}

void Hmc6343::decode(const std::uint8_t bytes[6], std::int16_t raw_S[3]) {
  for (int i = 0; i < 3; ++i) {
    raw_S[i] = hmc6343::be16(&bytes[static_cast<std::size_t>(2 * i)]);
  }
}

bool Hmc6343::to_body(const Hmc6343Config& cfg, const std::int16_t raw_S[3], std::int32_t b_B[3]) {
  std::int32_t c_S[3];
  for (int i = 0; i < 3; ++i) {
    const std::int32_t r = raw_S[i];
    if (r >= cfg.full_scale_counts || r <= -cfg.full_scale_counts) {
      return false;  // saturated: the true field is unknown on this axis
    }
    c_S[i] = r - cfg.offset_S[i];
  }
  for (int i = 0; i < 3; ++i) {
    const std::uint8_t ax = cfg.map_BS.axis[i];
    const std::int32_t v = c_S[ax < 3 ? ax : i];  // an invalid index falls back to identity
    b_B[i] = cfg.map_BS.sign[i] < 0 ? -v : v;
  }
  return true;
}

bool Hmc6343::stuck(const std::int16_t raw_S[3]) {
  if (cfg_.stuck_samples == 0) {
    return false;
  }
  const bool same = have_prev_ && raw_S[0] == prev_S_[0] && raw_S[1] == prev_S_[1] && raw_S[2] == prev_S_[2];
  same_run_ = same ? static_cast<std::uint16_t>(same_run_ < 0xFFFF ? same_run_ + 1 : same_run_) : 1;
  for (int i = 0; i < 3; ++i) {
    prev_S_[i] = raw_S[i];
  }
  have_prev_ = true;
  return same_run_ >= cfg_.stuck_samples;
}

MagCounts Hmc6343::fetch(TimeUs now_us) {
  MagCounts out{};
  out.t_us = t_req_us_;
  if (bus_ == nullptr) {
    out.error = MagError::kAbsent;
    return out;
  }
  if (!pending_) {
    ++faults_.no_request;
    out.error = MagError::kNoRequest;
    return out;
  }
  pending_ = false;
  if (now_us < t_req_us_ + cfg_.response_delay_us) {
    ++faults_.too_early;
    out.error = MagError::kTooEarly;
    return out;
  }
  std::uint8_t bytes[6] = {};
  const Status s = bus_->read(cfg_.addr7, bytes, sizeof bytes);
  if (!ok(s)) {
    count_status(s);
    out.error = MagError::kIo;
    return out;
  }
  decode(bytes, raw_S_);
  if (!to_body(cfg_, raw_S_, out.b_B)) {
    ++faults_.range;
    out.error = MagError::kRange;
    return out;
  }
  if (stuck(raw_S_)) {
    ++faults_.stuck;
    out.error = MagError::kStuck;
    return out;
  }
  out.valid = true;
  out.error = MagError::kNone;
  ++faults_.samples;
  return out;
}

}  // namespace adcs::drivers
