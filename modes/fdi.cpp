// FDI detectors and supervisor; see fdi.hpp.
#include "modes/fdi.hpp"

namespace adcs::modes {

namespace {

std::int32_t iabs(std::int32_t x) { return x < 0 ? -x : x; }

std::int64_t norm2(const std::int32_t v[3]) {
  std::int64_t s = 0;
  for (int i = 0; i < 3; ++i) s += static_cast<std::int64_t>(v[i]) * v[i];
  return s;
}

}  // namespace

void SensorMonitor::clear() {
  const SensorHealthConfig c = cfg_;
  *this = SensorMonitor(c);
}

void SensorMonitor::check_sample(const std::int32_t v[3]) {
  // Stuck: every axis within stuck_tol of the reference sample for stuck_samples samples.
  if (cfg_.stuck_samples > 0) {
    bool same = stuck_n_ > 0;
    for (int i = 0; i < 3 && same; ++i) same = iabs(v[i] - stuck_ref_[i]) <= cfg_.stuck_tol;
    if (same) {
      if (++stuck_n_ >= cfg_.stuck_samples) fault_ = SensorFault::Stuck;
    } else {
      for (int i = 0; i < 3; ++i) stuck_ref_[i] = v[i];
      stuck_n_ = 1;
    }
  }
  // Noisy: mean square second difference over a window.
  if (cfg_.noise_window > 0 && have_prev_ >= 2) {
    // Count samples whose squared second difference (any axis) exceeds the limit: a step
    // (dead unit, field jump) hits two samples, noise hits most of them.
    bool over = false;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t d2 = static_cast<std::int64_t>(v[i]) - 2 * static_cast<std::int64_t>(prev_[1][i]) + prev_[0][i];
      over = over || d2 * d2 > cfg_.noise_d2_limit;
    }
    if (over) ++d2_over_;
    if (++d2_n_ >= cfg_.noise_window) {
      if (4U * d2_over_ > d2_n_) fault_ = SensorFault::Noisy;
      d2_over_ = 0;
      d2_n_ = 0;
    }
  }
  for (int i = 0; i < 3; ++i) {
    prev_[0][i] = prev_[1][i];
    prev_[1][i] = v[i];
  }
  if (have_prev_ < 2) ++have_prev_;
  // Range of the norm.
  if (cfg_.range_samples > 0) {
    const std::int64_t n2 = norm2(v);
    const bool out = n2 < cfg_.min_norm * cfg_.min_norm || n2 > cfg_.max_norm * cfg_.max_norm;
    range_n_ = out ? static_cast<std::uint16_t>(range_n_ + 1) : 0;
    if (range_n_ >= cfg_.range_samples) fault_ = SensorFault::OutOfRange;
  }
}

SensorFault SensorMonitor::update(bool read_ok, const std::int32_t v[3]) {
  if (fault_ != SensorFault::None) return fault_;
  if (!read_ok) {
    ++bus_run_;
    bus_score_ += 8;
    if ((cfg_.bus_consecutive > 0 && bus_run_ >= cfg_.bus_consecutive) ||
        (cfg_.bus_score_limit > 0 && bus_score_ >= cfg_.bus_score_limit)) {
      fault_ = SensorFault::Bus;
    }
    return fault_;
  }
  bus_run_ = 0;
  if (bus_score_ > 0) --bus_score_;
  check_sample(v);
  return fault_;
}

CoilFault CoilMonitor::trial(const CoilTrial& t) {
  if (fault_ != CoilFault::None) return fault_;
  const std::int64_t e2 = norm2(t.expected_dB) + norm2(t.expected2_dB);
  if (e2 == 0) return fault_;  // nothing commanded: no information
  std::int64_t dot = 0;
  for (int i = 0; i < 3; ++i) {
    dot += static_cast<std::int64_t>(t.measured_dB[i]) * t.expected_dB[i] +
           static_cast<std::int64_t>(t.measured2_dB[i]) * t.expected2_dB[i];
  }
  const bool weak = dot * 100 < e2 * cfg_.ratio_min_pct;
  if (!weak) {
    fails_ = 0;
    return fault_;
  }
  if (++fails_ < cfg_.fail_limit) return fault_;
  CoilFault f = CoilFault::NoField;  // no current measurement, or one in between
  if (t.current_valid && t.current_mA <= cfg_.current_open_mA) f = CoilFault::Open;
  if (t.current_valid && t.current_mA >= cfg_.current_short_mA) f = CoilFault::Shorted;
  fault_ = f;
  return fault_;
}

SensorFault GyroMonitor::check(Axis& a, const GyroReading& r, int i) {
  if (((r.read_ok >> i) & 1U) == 0) {
    a.have_prev = 0;
    a.stuck_n = 0;
    if (++a.bus_run >= cfg_.bus_consecutive) return SensorFault::Bus;
    return SensorFault::None;
  }
  a.bus_run = 0;
  if (((r.saturated >> i) & 1U) != 0) {  // not latched (see GyroHealthConfig); skip the checks
    ++saturated_;
    a.have_prev = 0;
    a.stuck_n = 0;
    return SensorFault::None;
  }
  const std::int32_t c = r.counts[i];
  if (a.stuck_n > 0 && iabs(c - a.stuck_ref) <= cfg_.stuck_tol_counts) {
    if (cfg_.stuck_samples > 0 && ++a.stuck_n >= cfg_.stuck_samples) return SensorFault::Stuck;
  } else {
    a.stuck_ref = c;
    a.stuck_n = 1;
  }
  const std::int32_t w = r.w_mdps[i];
  if (cfg_.noise_window > 0 && a.have_prev >= 2) {
    const std::int64_t d2 = std::int64_t{w} - 2 * std::int64_t{a.prev[1]} + a.prev[0];
    if (d2 * d2 > cfg_.noise_d2_limit) ++a.d2_over;
    if (++a.d2_n >= cfg_.noise_window) {
      const bool noisy = 4U * a.d2_over > a.d2_n;
      a.d2_over = 0;
      a.d2_n = 0;
      if (noisy) return SensorFault::Noisy;
    }
  }
  a.prev[0] = a.prev[1];
  a.prev[1] = w;
  if (a.have_prev < 2) ++a.have_prev;
  return SensorFault::None;
}

std::uint8_t GyroMonitor::update(const GyroReading& r) {
  if (cfg_.bus_consecutive == 0) return 0;  // FDI off
  std::uint8_t latched = 0;
  for (int i = 0; i < 3; ++i) {
    Axis& a = axis_[i];
    if (a.fault != SensorFault::None) continue;
    a.fault = check(a, r, i);
    if (a.fault != SensorFault::None) latched = static_cast<std::uint8_t>(latched | (1U << i));
  }
  return latched;
}

std::uint8_t GyroMonitor::failed_mask() const {
  std::uint8_t m = 0;
  for (int i = 0; i < 3; ++i) {
    if (axis_[i].fault != SensorFault::None) m = static_cast<std::uint8_t>(m | (1U << i));
  }
  return m;
}

Supervisor::Supervisor(const SupervisorConfig& c) : cfg_(c), gyro_(c.gyro) { reset(c); }

void Supervisor::reset(const SupervisorConfig& c) {
  cfg_ = c;
  gyro_ = GyroMonitor(c.gyro);
  for (SensorFault& f : gyro_latched_) f = SensorFault::None;
  for (SensorMonitor& m : mag_) m = SensorMonitor(c.mag);
  for (CoilMonitor& m : coil_) m = CoilMonitor(c.coil);
  for (bool& b : inhibited_) b = false;
  for (bool& b : forced_) b = false;
  active_mag_ = 0;
  mask_ = 0;
  select();
  FdiEvent e{};
  while (events_.pop(e)) {
  }
}

void Supervisor::push(FdiEventKind k, int unit, int detail) {
  FdiEvent e;
  e.kind = k;
  e.unit = static_cast<std::uint8_t>(unit);
  e.detail = static_cast<std::uint8_t>(detail);
  events_.push(e);
}

void Supervisor::select() {
  int mag = -1;
  for (int u = 0; u < kMagUnits && mag < 0; ++u) {
    if (mag_[u].fault() == SensorFault::None) mag = u;
  }
  if (mag != active_mag_) push(FdiEventKind::MagSwitched, active_mag_ < 0 ? 0xFF : active_mag_, mag < 0 ? 0xFF : mag);
  active_mag_ = mag;
  std::uint16_t mask = 0;
  for (int axis = 0; axis < 3; ++axis) {
    // Preference order: air core half A, half B, iron core (or iron core first for set 2).
    const int air_a = axis, air_b = axis + 3, iron = axis + 6;
    const int order[3] = {cfg_.magnetorquer_set == 2 ? iron : air_a, cfg_.magnetorquer_set == 2 ? air_a : air_b,
                          cfg_.magnetorquer_set == 2 ? air_b : iron};
    std::uint16_t bits = 0;
    for (int d : order) {
      const bool usable = !inhibited_[d] && coil_[d].fault() == CoilFault::None;
      const bool in_set = (d >= 6) == (cfg_.magnetorquer_set == 2);  // Table H.2 magnetorquer_set
      if (forced_[d] || (usable && in_set && ((cfg_.drivers_enabled >> d) & 1U) != 0)) bits = static_cast<std::uint16_t>(bits | (1U << d));
    }
    for (int d : order) {
      if (bits != 0) break;
      if (!inhibited_[d] && coil_[d].fault() == CoilFault::None) bits = static_cast<std::uint16_t>(1U << d);
    }
    mask = static_cast<std::uint16_t>(mask | bits);
  }
  if (mask != mask_) push(FdiEventKind::DriverSwitched, mask & 0xFF, mask >> 8);  // the fresh mask
  mask_ = mask;
}

void Supervisor::mag_sample(int unit, bool read_ok, const std::int32_t b_nT[3]) {
  if (unit < 0 || unit >= kMagUnits) return;
  const SensorFault before = mag_[unit].fault();
  const SensorFault f = mag_[unit].update(read_ok, b_nT);
  if (f != before) {
    push(FdiEventKind::MagFault, unit, static_cast<int>(f));
    select();
  }
}

void Supervisor::gyro_sample(const GyroReading& r) {
  const std::uint8_t before = gyro_failed();
  const std::uint8_t latched = gyro_.update(r);
  for (int i = 0; i < 3; ++i) {
    if (((latched >> i) & 1U) != 0 && ((before >> i) & 1U) == 0) push(FdiEventKind::GyroFault, i, static_cast<int>(gyro_.fault(i)));
  }
}

void Supervisor::latch_gyro(std::uint8_t axes, SensorFault f) {
  if (f == SensorFault::None) return;
  for (int i = 0; i < 3; ++i) {
    if (((axes >> i) & 1U) == 0 || gyro_fault(i) != SensorFault::None) continue;
    gyro_latched_[i] = f;
    push(FdiEventKind::GyroFault, i, static_cast<int>(f));
  }
}

std::uint8_t Supervisor::gyro_failed() const {
  std::uint8_t m = gyro_.failed_mask();
  for (int i = 0; i < 3; ++i) {
    if (gyro_latched_[i] != SensorFault::None) m = static_cast<std::uint8_t>(m | (1U << i));
  }
  return m;
}

void Supervisor::coil_trial(int driver, const CoilTrial& t) {
  if (driver < 0 || driver >= kDrivers) return;
  const CoilFault before = coil_[driver].fault();
  const CoilFault f = coil_[driver].trial(t);
  if (f != before) {
    push(FdiEventKind::CoilFault, driver, static_cast<int>(f));
    select();
  }
}

void Supervisor::latch_coil(int driver, CoilFault f) {
  if (driver < 0 || driver >= kDrivers || f == CoilFault::None || coil_[driver].fault() != CoilFault::None) return;
  coil_[driver].latch(f);
  push(FdiEventKind::CoilFault, driver, static_cast<int>(f));
  select();
}

void Supervisor::ground_disable(int driver) {
  if (driver < 0 || driver >= kDrivers) return;
  inhibited_[driver] = true;
  forced_[driver] = false;
  push(FdiEventKind::GroundOverride, driver, 0);
  select();
}

void Supervisor::ground_enable(int driver) {
  if (driver < 0 || driver >= kDrivers) return;
  inhibited_[driver] = false;
  forced_[driver] = true;
  coil_[driver].clear();
  push(FdiEventKind::GroundOverride, driver, 1);
  select();
}

void Supervisor::set_drivers_enabled(std::uint16_t mask) {
  cfg_.drivers_enabled = static_cast<std::uint16_t>(mask & 0x01FFU);
  select();
}

std::uint16_t Supervisor::failed_drivers() const {
  std::uint16_t m = 0;
  for (int d = 0; d < kDrivers; ++d) {
    if (coil_[d].fault() != CoilFault::None) m = static_cast<std::uint16_t>(m | (1U << d));
  }
  return m;
}

std::uint8_t Supervisor::faults() const {
  std::uint8_t f = 0;
  if (active_mag_ < 0) f = static_cast<std::uint8_t>(f | kFaultNoMagnetometer);
  int axes = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if ((mask_ & ((1U << axis) | (1U << (axis + 3)) | (1U << (axis + 6)))) != 0) ++axes;
  }
  if (axes < 3) f = static_cast<std::uint8_t>(f | kFaultNoActuators);
  if (cfg_.board == Board::Adcs2 && gyro_failed() != 0) {
    f = static_cast<std::uint8_t>(f | kFaultNoPointingSensors);
  }
  return f;
}

}  // namespace adcs::modes
