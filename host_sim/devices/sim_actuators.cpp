#include "host_sim/devices/sim_actuators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host_sim/devices/coil_field.hpp"

namespace adcs::sim {

using math::Vec3d;

ActuatorConfig seed_actuator_config() {
  ActuatorConfig c;
  constexpr double kAlphaCu = 3.93e-3;  // [1/K] annealed copper at 20 °C
  constexpr double kPi = math::kPi<double>;
  // Table 3.8: 1.25 V / 15.78 mA = 79.21 Ω at 85 °C -> R_293 (same derivation as bdot scaling).
  const double r85 = 1.25 / 0.01578;
  const double r293_air = r85 / (1.0 + kAlphaCu * (358.15 - 293.0));
  // 99 % discharge in 0.33481 ms -> τ = 0.33481 ms / ln 100 at the 85 °C design resistance.
  const double l_air = (0.33481e-3 / std::log(100.0)) * r85;
  // Table 3.10 iron core: 200 turns on Ø 10 mm × 10 mm, μ_r = 1000; wire 200 π 10 mm of AWG 36.
  const double a_core = kPi * 0.005 * 0.005;
  const double r293_iron = 200.0 * kPi * 0.010 * 1.68e-8 / (kPi * 0.065e-3 * 0.065e-3);
  const double l_iron = 1000.0 * kMu0 * 200.0 * 200.0 * a_core / 0.010;
  // Project geometry (docs/DEVICES.md): air coils on the inner side of the +x, +y, +z panels,
  // both sets of an axis wound on the same frame; iron cores on the ADCS PCB corner.
  const Vec3d air_centre[3] = {{0.045, 0.0, 0.0}, {0.0, 0.045, 0.0}, {0.0, 0.0, 0.05}};
  const Vec3d iron_centre[3] = {{-0.03, -0.035, -0.03}, {-0.035, -0.025, -0.03}, {-0.03, -0.025, -0.035}};
  for (int axis = 0; axis < 3; ++axis) {
    for (int set = 0; set < 2; ++set) {
      CoilParams& p = c.coils[static_cast<std::size_t>(coil_index(axis, set))];
      p.kind = CoilKind::kAirCore;
      p.turns = 250.0;
      p.side_m = 0.075;
      p.dipole_per_amp = 250.0 * 0.075 * 0.075;
      p.r293_ohm = r293_air;
      p.alpha_per_K = kAlphaCu;
      p.r_ext_ohm = 0.0;
      p.inductance_H = l_air;
      p.axis_B = Vec3d::Unit(axis);
      p.centre_B = air_centre[axis];
    }
    CoilParams& q = c.coils[static_cast<std::size_t>(coil_index(axis, 2))];
    q.kind = CoilKind::kIronCore;
    q.turns = 200.0;
    q.side_m = 0.0;
    q.dipole_per_amp = 1000.0 * 200.0 * a_core;
    q.r293_ohm = r293_iron;
    q.alpha_per_K = kAlphaCu;
    q.r_ext_ohm = 62.5;
    q.inductance_H = l_iron;
    q.axis_B = Vec3d::Unit(axis);
    q.centre_B = iron_centre[axis];
  }
  c.coil_temp_C.fill(30.0);
  return c;
}

SimActuators::SimActuators(const ActuatorConfig& config, double t0_s)
    : cfg_(config), t_state_(t0_s), t_window_(t0_s) {
  for (int k = 0; k < kNumCoils; ++k) {
    coil_[k].configure(cfg_.coils[k], cfg_.coil_temp_C[k]);
    temp_C_[k] = cfg_.coil_temp_C[k];
  }
  for (auto& b : out_) b.duty.fill(5000);
  pending_.reserve(256);
}

void SimActuators::push(const Event& e) {
  // Keep pending_ sorted by (t, seq): commands usually arrive in time order (append).
  auto it = std::upper_bound(pending_.begin(), pending_.end(), e, [](const Event& a, const Event& b) {
    return a.t_s < b.t_s || (a.t_s == b.t_s && a.seq < b.seq);
  });
  pending_.insert(it, e);
}

void SimActuators::command_duty(int board, int coil, std::uint16_t duty, double t_s) {
  if (board < 1 || board > kNumBoards || coil < 0 || coil >= kNumCoils) {
    throw std::out_of_range("SimActuators::command_duty: board 1..2, coil 0..8");
  }
  push({t_s, seq_++, EvKind::kDuty, static_cast<std::int8_t>(board), static_cast<std::int8_t>(coil), duty});
}

void SimActuators::command_enable(int board, int driver, bool on, double t_s) {
  if (board < 1 || board > kNumBoards || driver < 1 || driver > kNumCoils) {
    throw std::out_of_range("SimActuators::command_enable: board 1..2, driver 1..9");
  }
  push({t_s, seq_++, EvKind::kEnable, static_cast<std::int8_t>(board), static_cast<std::int8_t>(driver - 1),
        static_cast<std::uint16_t>(on ? 1 : 0)});
}

void SimActuators::command_arbitration(bool high, double t_s) {
  arb_requested_ = high;
  push({t_s, seq_++, EvKind::kArb, 2, 0, static_cast<std::uint16_t>(high ? 1 : 0)});
}

void SimActuators::apply(const Event& e) {
  BoardOut& b = out_[static_cast<std::size_t>(e.board - 1)];
  switch (e.kind) {
    case EvKind::kDuty:
      if (cfg_.shared_axis_pwm) {
        const int axis = e.index % 3;
        for (int set = 0; set < 3; ++set) b.duty[static_cast<std::size_t>(coil_index(axis, set))] = e.value;
      } else {
        b.duty[static_cast<std::size_t>(e.index)] = e.value;
      }
      break;
    case EvKind::kEnable: b.enable[static_cast<std::size_t>(e.index)] = e.value != 0; break;
    case EvKind::kArb: arb_line_ = e.value != 0; break;
  }
  refresh_voltages();
}

void SimActuators::refresh_voltages() {
  const BoardOut& b = out_[static_cast<std::size_t>(controlling_board() - 1)];
  for (int k = 0; k < kNumCoils; ++k) {
    const double v = b.enable[k] ? cfg_.supply_V * (2.0 * b.duty[k] / 10000.0 - 1.0) : 0.0;
    coil_[k].set_voltage(v);
  }
}

void SimActuators::integrate(double dt) {
  if (dt <= 0.0) return;
  const BoardOut& b = out_[static_cast<std::size_t>(controlling_board() - 1)];
  for (int k = 0; k < kNumCoils; ++k) {
    const double before = int_i_[k];
    coil_[k].advance(dt, int_i_[k], int_i2_[k]);
    if (!coil_[k].shorted()) int_iw_[k] += int_i_[k] - before;
    if (b.enable[k]) int_on_[k] += dt;
  }
}

void SimActuators::advance_to(double t_s) {
  std::size_t n = 0;
  for (; n < pending_.size() && pending_[n].t_s <= t_s; ++n) {
    const Event& e = pending_[n];
    if (e.t_s > t_state_) {
      integrate(e.t_s - t_state_);
      t_state_ = e.t_s;
    }
    apply(e);
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
  if (t_s > t_state_) {
    integrate(t_s - t_state_);
    t_state_ = t_s;
  }
}

ActuatorOutput SimActuators::evaluate(double period_s) {
  ActuatorOutput o;
  o.t_start_s = t_window_;
  o.t_end_s = t_window_ + period_s;
  advance_to(o.t_end_s);
  const double span = std::max(t_state_ - t_window_, 1e-300);
  for (int k = 0; k < kNumCoils; ++k) {
    o.current_avg_A[k] = int_i_[k] / span;
    o.current_end_A[k] = coil_[k].current();
    o.coil_power_W[k] = int_i2_[k] * coil_[k].resistance() / span;
    o.on_fraction[k] = int_on_[k] / span;
    o.driver_power_W[k] = cfg_.driver_power_W * o.on_fraction[k];
    o.dipole_B += cfg_.coils[k].axis_B * (cfg_.coils[k].dipole_per_amp * int_iw_[k] / span);
    o.coil_power_total_W += o.coil_power_W[k];
    o.driver_power_total_W += o.driver_power_W[k];
  }
  o.total_power_W = o.coil_power_total_W + o.driver_power_total_W;
  o.controlling_board = controlling_board();
  int_i_.fill(0.0);
  int_i2_.fill(0.0);
  int_on_.fill(0.0);
  int_iw_.fill(0.0);
  t_window_ = t_state_;
  return o;
}

Vec3d SimActuators::coil_field_per_amp(int coil, const Vec3d& p) const {
  const CoilParams& c = cfg_.coils[static_cast<std::size_t>(coil)];
  if (c.side_m > 0.0) return c.turns * square_loop_field_per_amp(c.centre_B, c.axis_B, c.side_m, p);
  return dipole_field(c.axis_B * c.dipole_per_amp, p - c.centre_B);
}

int SimActuators::register_field_point(const Vec3d& position_B) {
  std::array<Vec3d, kNumCoils> k{};
  for (int c = 0; c < kNumCoils; ++c) k[c] = coil_field_per_amp(c, position_B);
  points_.push_back(k);
  return static_cast<int>(points_.size()) - 1;
}

Vec3d SimActuators::coil_field_at_magnetometer_B(double t_s, int point) {
  advance_to(t_s);
  const auto& k = points_.at(static_cast<std::size_t>(point));
  Vec3d b = Vec3d::Zero();
  for (int c = 0; c < kNumCoils; ++c) {
    const double i = coil_[c].winding_current();
    if (i != 0.0) b += k[c] * i;
  }
  return b;
}

Vec3d SimActuators::coil_field_at_point_B(double t_s, const Vec3d& position_B) {
  advance_to(t_s);
  Vec3d b = Vec3d::Zero();
  for (int c = 0; c < kNumCoils; ++c) b += coil_field_per_amp(c, position_B) * coil_[c].winding_current();
  return b;
}

double SimActuators::coil_current_A(int coil, double t_s) {
  advance_to(t_s);
  return coil_.at(static_cast<std::size_t>(coil)).current();
}

void SimActuators::set_coil_temperature_C(int coil, double t_C) {
  coil_.at(static_cast<std::size_t>(coil)).set_temperature_C(t_C);
  temp_C_[static_cast<std::size_t>(coil)] = t_C;
}

void SimActuators::set_all_coil_temperatures_C(double t_C) {
  for (auto& c : coil_) c.set_temperature_C(t_C);
  temp_C_.fill(t_C);
}

void SimActuators::set_coil_shorted(int coil, bool shorted) {
  coil_.at(static_cast<std::size_t>(coil)).set_shorted(shorted);
}

void SimActuators::set_coil_open(int coil, bool open) {
  coil_.at(static_cast<std::size_t>(coil)).set_open(open);
  refresh_voltages();
}

}  // namespace adcs::sim
