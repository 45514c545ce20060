#include "host_sim/runner/fault_injector.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "host_sim/devices/rng.hpp"
#include "host_sim/devices/sim_board.hpp"

namespace adcs::sim {
namespace {

bool is_board_kind(const std::string& k) { return k == "reset" || k == "brownout" || k == "hang"; }
bool is_mag_kind(const std::string& k) { return k == "mag_dropout" || k == "mag_fail" || k == "mag_stuck"; }
bool is_coil_kind(const std::string& k) { return k == "coil_open" || k == "coil_short"; }
bool is_gyro_kind(const std::string& k) { return k == "gyro_stuck" || k == "gyro_dead" || k == "gyro_noisy"; }

/// "driver1".."driver9" or "coil.<x|y|z>.<air_a|air_b|iron>" -> coil index 0..8, -1 if neither.
int coil_of(const std::string& t) {
  if (t.size() == 7 && t.compare(0, 6, "driver") == 0 && t[6] >= '1' && t[6] <= '9') return t[6] - '1';
  const char* axes[3] = {"x", "y", "z"};
  const char* sets[3] = {"air_a", "air_b", "iron"};
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 3; ++s)
      if (t == std::string("coil.") + axes[a] + "." + sets[s]) return coil_index(a, s);
  return -1;
}

}  // namespace

FaultInjector::FaultInjector(const std::vector<Fault>& faults, const std::vector<std::string>& boards) {
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const Fault& f = faults[i];
    const std::string where = "faults[" + std::to_string(i) + "] (" + f.kind + "): ";
    if (!is_board_kind(f.kind) && !is_mag_kind(f.kind) && !is_coil_kind(f.kind) && !is_gyro_kind(f.kind)) {
      throw std::invalid_argument(where +
                                  "kind must be reset, brownout, hang, mag_dropout, mag_fail, mag_stuck, coil_open, coil_short, "
                                  "gyro_stuck, gyro_dead or gyro_noisy");
    }
    if (!(f.t_s >= 0.0) || !(f.value >= 0.0) || !std::isfinite(f.value)) {
      throw std::invalid_argument(where + "t_s and value must be >= 0");
    }
    Entry e;
    e.t_us = static_cast<TimeUs>(std::llround(f.t_s * 1e6));
    e.kind = f.kind;
    e.value = f.value;
    std::string t = f.target == "all" ? "" : f.target;
    if (is_coil_kind(f.kind)) {
      e.unit = coil_of(f.target);
      if (e.unit < 0) {
        throw std::invalid_argument(where + "target must be driver1..driver9 or coil.<x|y|z>.<air_a|air_b|iron>, got \"" +
                                    f.target + "\"");
      }
    } else if (is_gyro_kind(f.kind)) {
      const std::string unit = t.compare(0, 6, "adcs2.") == 0 ? t.substr(6) : t;
      e.board = "adcs2";
      if (unit == "gyro") e.unit = -1;
      else if (unit == "gyro.x") e.unit = 0;
      else if (unit == "gyro.y") e.unit = 1;
      else if (unit == "gyro.z") e.unit = 2;
      else throw std::invalid_argument(where + "target must be [adcs2.]gyro, gyro.x, gyro.y or gyro.z, got \"" + f.target + "\"");
      if (f.kind == "gyro_noisy" && !(f.value > 0.0)) throw std::invalid_argument(where + "value (noise sigma, deg/s) must be > 0");
    } else if (is_mag_kind(f.kind)) {
      const std::size_t dot = t.find('.');
      const std::string unit = dot == std::string::npos ? t : t.substr(dot + 1);
      e.board = dot == std::string::npos ? "" : t.substr(0, dot);
      if (unit == "mag0") e.unit = 0;
      else if (unit == "mag1") e.unit = 1;
      else if (unit == "mag") e.unit = -1;
      else throw std::invalid_argument(where + "target must be [board.]mag0, mag1 or mag, got \"" + f.target + "\"");
      if (f.kind == "mag_dropout" && !(f.value > 0.0)) throw std::invalid_argument(where + "value (dropout length, s) must be > 0");
    } else {
      e.board = t;
    }
    if (!e.board.empty()) {
      bool found = false;
      for (const std::string& b : boards) found = found || b == e.board;
      if (!found) throw std::invalid_argument(where + "board \"" + e.board + "\" is not in sim.boards");
    }
    entries_.push_back(e);
  }
}

void FaultInjector::apply(TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes) {
  for (Entry& e : entries_) {
    if (e.done || e.t_us > t_us) continue;
    e.done = true;
    start(e, t_us, nodes);
  }
  for (std::size_t i = 0; i < pending_.size();) {
    Pending& p = pending_[i];
    if (p.t_end_us > t_us) {
      ++i;
      continue;
    }
    if (p.coil >= 0) {
      SimActuators& a = nodes[p.node]->board().actuators();
      a.set_coil_open(p.coil, false);
      a.set_coil_shorted(p.coil, false);
      pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    if (p.gyro_axis >= 0) {
      nodes[p.node]->board().sim_adc().connect(static_cast<std::uint8_t>(kAdcGyro + p.gyro_axis), p.saved_source);
      pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    Hmc6343Device& m = nodes[p.node]->board().magnetometer(p.unit);
    if (p.stuck) m.model().set_params(p.saved);
    else m.set_failed(false);
    pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

void FaultInjector::start_coil(const Entry& e, TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes) {
  if (nodes.empty()) return;
  ++injected_;
  SimActuators& a = nodes[0]->board().actuators();  // shared by every board
  if (e.kind == "coil_open") a.set_coil_open(e.unit, true);
  else a.set_coil_shorted(e.unit, true);
  if (e.value > 0.0) {
    Pending p;
    p.node = 0;
    p.coil = e.unit;
    p.t_end_us = t_us + static_cast<TimeUs>(std::llround(e.value * 1e6));
    pending_.push_back(p);
  }
}

void FaultInjector::start(const Entry& e, TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes) {
  if (is_coil_kind(e.kind)) {
    start_coil(e, t_us, nodes);
    return;
  }
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    FirmwareNode& node = *nodes[n];
    if (!e.board.empty() && e.board != node.name()) continue;
    ++injected_;
    if (e.kind == "reset") node.reset(t_us, modes::ResetCause::External);
    else if (e.kind == "brownout") node.power_cycle(t_us, e.value > 0.0 ? e.value : 1.0);
    else if (e.kind == "hang") node.hang(t_us, e.value);
    else if (is_gyro_kind(e.kind)) {
      for (int a = 0; a < 3; ++a) {
        if (e.unit < 0 || e.unit == a) start_gyro(e, t_us, n, node, a);
      }
    } else {
      for (int u = 0; u < 2; ++u) {
        if (e.unit < 0 || e.unit == u) start_mag(e, t_us, n, node, u);
      }
    }
  }
}

void FaultInjector::start_gyro(const Entry& e, TimeUs t_us, std::size_t n, FirmwareNode& node, int axis) {
  SimAdc& adc = node.board().sim_adc();
  const auto ch = static_cast<std::uint8_t>(kAdcGyro + axis);
  Pending p;
  p.node = n;
  p.gyro_axis = axis;
  p.saved_source = adc.source(ch);
  p.t_end_us = e.value > 0.0 && e.kind != "gyro_noisy" ? t_us + static_cast<TimeUs>(std::llround(e.value * 1e6)) : ~TimeUs{0};
  if (e.kind == "gyro_stuck") {
    const double v = p.saved_source ? p.saved_source() : 0.0;
    adc.connect(ch, [v]() { return v; });
  } else if (e.kind == "gyro_dead") {
    adc.connect(ch, SimAdc::Source{});  // unconnected: every read fails
  } else {
    // White noise of σ [°/s] on top of the healthy output (15 mV/(°/s), GyroParams).
    const double sigma_V = e.value * node.board().gyro().params().sensitivity_V_per_deg_s;
    auto rng = std::make_shared<Rng>(derive_seed(0x6779726FULL, static_cast<std::uint64_t>(axis)));
    SimAdc::Source src = p.saved_source;
    adc.connect(ch, [src, sigma_V, rng]() { return (src ? src() : 0.0) + sigma_V * rng->gauss(); });
  }
  pending_.push_back(p);
}

void FaultInjector::start_mag(const Entry& e, TimeUs t_us, std::size_t n, FirmwareNode& node, int unit) {
  Hmc6343Device& m = node.board().magnetometer(unit);
  Pending p;
  p.node = n;
  p.unit = unit;
  p.t_end_us = e.value > 0.0 && e.kind != "mag_fail" ? t_us + static_cast<TimeUs>(std::llround(e.value * 1e6))
                                                      : ~TimeUs{0};
  if (e.kind == "mag_stuck") {
    // Output frozen: (I + G) = 0, no noise, bias = the present field in sensor axes.
    p.stuck = true;
    p.saved = m.model().params();
    MagnetometerParams q = p.saved;
    const double t_s = static_cast<double>(t_us) * 1e-6;
    q.bias_S = q.dcm_SB * node.board().field_at_magnetometer_B(unit, t_s);
    q.gain_G = -math::Mat3d::Identity();
    q.noise_angle_rad = 0.0;
    q.noise_sigma_T = 0.0;
    m.model().set_params(q);
  } else {
    m.set_failed(true);
  }
  pending_.push_back(p);
}

}  // namespace adcs::sim
