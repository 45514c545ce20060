#include "drivers/hbridge/hbridge.hpp"

namespace adcs::drivers {

std::uint16_t HbridgeDriver::clamp_duty(std::uint16_t d) {
  const std::uint16_t lo = static_cast<std::uint16_t>(cfg_.duty_mid - cfg_.duty_max_delta);
  const std::uint16_t hi = static_cast<std::uint16_t>(cfg_.duty_mid + cfg_.duty_max_delta);
  if (d < lo || d > hi) {
    ++faults_.clamped;
    return d < lo ? lo : hi;
  }
  return d;
}

void HbridgeDriver::write_duties(const std::uint16_t duty[kCoilAxes]) {
  for (int i = 0; i < kCoilAxes; ++i) {
    if (out_.pwm[i] != nullptr && !ok(out_.pwm[i]->set_duty(duty[i]))) {
      ++faults_.pwm_errors;
    }
  }
}

void HbridgeDriver::write_enables(std::uint16_t mask) {
  for (int d = 0; d < kCoilDrivers; ++d) {
    if (out_.enable[d] != nullptr) {
      out_.enable[d]->write(((mask >> d) & 1U) != 0U);
    }
  }
}

void HbridgeDriver::off() {
  write_enables(0);  // enables first: the bridge stops driving before the duty changes
  const std::uint16_t mid[kCoilAxes] = {cfg_.duty_mid, cfg_.duty_mid, cfg_.duty_mid};
  write_duties(mid);
  driving_ = false;
}

void HbridgeDriver::init() {
  off();
  win_ = ActuationWindow{};
  measured_ = true;
}

void HbridgeDriver::apply(const CoilDrive& d, TimeUs now_us, bool allowed) {
  ++faults_.applies;
  if (!measured_ && win_.valid) {
    ++faults_.windows_missed;
  }
  const bool timing_ok = d.period_us >= cfg_.min_period_us && d.on_time_us <= d.measure_start_us &&
                         d.measure_start_us + d.measure_window_us <= d.period_us;
  ActuationWindow w{};
  w.valid = true;
  w.t_on_us = now_us;
  w.t_next_us = now_us + (timing_ok ? d.period_us : cfg_.min_period_us);
  w.t_off_us = now_us + (timing_ok ? d.on_time_us : 0U);
  w.t_measure_us = now_us + (timing_ok ? d.measure_start_us : 0U);
  w.t_measure_end_us = w.t_measure_us + (timing_ok ? d.measure_window_us : 0U);
  std::uint16_t mask = d.driver_enable_mask;
  if ((mask & ~kAllDriversMask) != 0U) {
    ++faults_.bad_mask;
    mask = static_cast<std::uint16_t>(mask & kAllDriversMask);
  }
  for (int i = 0; i < kCoilAxes; ++i) {
    w.duty_per_10k[i] = clamp_duty(d.duty_per_10k[i]);
  }
  if (!timing_ok) {
    ++faults_.bad_timing;
  }
  if (!allowed) {
    ++faults_.yielded;
  }
  measured_ = false;
  if (!timing_ok || !allowed || mask == 0U || d.on_time_us == 0U) {
    w.enable_mask = 0;
    w.t_off_us = now_us;
    win_ = w;
    off();
    return;
  }
  w.enable_mask = mask;
  win_ = w;
  write_enables(0);          // never drive with a stale duty
  write_duties(w.duty_per_10k);
  write_enables(mask);
  driving_ = true;
}

bool HbridgeDriver::service(TimeUs now_us, bool allowed) {
  if (driving_ && !allowed) {
    ++faults_.preempted;
    off();
  } else if (driving_ && now_us >= win_.t_off_us) {
    off();
  }
  if (!win_.valid || measured_ || driving_ || now_us < win_.t_measure_us) {
    return false;
  }
  if (now_us >= win_.t_measure_end_us) {
    return false;  // window passed (counted at the next apply)
  }
  measured_ = true;
  return true;
}

}  // namespace adcs::drivers
