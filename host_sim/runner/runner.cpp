#include "host_sim/runner/runner.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "host_sim/env/environment_model.hpp"
#include "host_sim/runner/csv_log.hpp"
#include "host_sim/runner/firmware_node.hpp"
#include "host_sim/truth/disturbances.hpp"
#include "host_sim/truth/rigid_body.hpp"

namespace adcs::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr TimeUs kPeriodUs = 100000;   // firmware control period
constexpr TimeUs kSlowPhaseUs = 50000; // 1 Hz slot phase (kSlowOffsetUs)

class Progress {
 public:
  Progress(bool enabled, double total_s) : enabled_(enabled), tty_(isatty(2) != 0), total_(total_s) {}
  void update(double t_s) {
    if (!enabled_) return;
    const double pct = 100.0 * t_s / total_;
    const double step = tty_ ? 1.0 : 10.0;
    if (pct + 1e-9 < next_pct_) return;
    next_pct_ = (std::floor(pct / step) + 1.0) * step;
    std::fprintf(stderr, tty_ ? "\r  sim %8.0f / %.0f s (%3.0f%%)" : "  sim %.0f / %.0f s (%.0f%%)\n", t_s,
                 total_, pct);
    std::fflush(stderr);
  }
  void done() {
    if (enabled_ && tty_) std::fputc('\n', stderr);
  }

 private:
  bool enabled_, tty_;
  double total_;
  double next_pct_ = 0.0;
};

/// Actuation of one period from the coil models. SimActuators reports the window-average
/// dipole, so the period is one segment holding that average (the torque of a constant
/// dipole is linear in m, so this is exact for the period-average torque).
PeriodActuation actuation(SimActuators& act, double period_s, const math::Vec3d& scale) {
  const ActuatorOutput o = act.evaluate(period_s);
  PeriodActuation a;
  a.segments.push_back({period_s, o.dipole_B.cwiseProduct(scale)});
  a.coil_power_W = o.coil_power_total_W;
  a.driver_power_W = o.driver_power_total_W;
  return a;
}

DeviceTruth device_truth(double t, const math::Vec3d& b_B, const RigidBodyState& x,
                         const math::Mat3d& dcm_BN, const EnvSample& es) {
  DeviceTruth d;
  d.t_s = t;
  d.b_B = b_B;
  d.omega_BN_B = x.omega_BN_B;
  d.sHat_B = dcm_BN * es.env.sun_N;
  d.illumination = es.env.illumination;
  d.albedo_B = dcm_BN * es.albedo_N;
  d.sun_irradiance = es.sun_irradiance;
  return d;
}

}  // namespace

void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  std::ofstream f(path);
  f << j.dump(2) << '\n';
  if (!f) throw std::runtime_error("cannot write " + path);
}

nlohmann::ordered_json run_simulation(const Scenario& sc, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  EnvironmentModel envm(sc.env);
  SpacecraftConfig truth_cfg = sc.spacecraft;
  truth_cfg.inertia_B = truth_inertia(sc);
  const Inertia inertia(truth_cfg.inertia_B);
  RigidBodyState x;
  x.q_BN = sc.q_BN;
  x.omega_BN_B = sc.omega_BN_B;

  ActuatorConfig act_cfg = seed_actuator_config();
  for (double& tc : act_cfg.coil_temp_C) tc = sc.actuators.coil_temp_C;
  SimActuators actuators(act_cfg, 0.0);
  std::vector<std::unique_ptr<FirmwareNode>> nodes;
  for (const std::string& b : sc.boards) nodes.push_back(make_firmware_node(b, sc, actuators));

  std::unique_ptr<CsvLog> log;
  if (!opt.out_dir.empty() && opt.write_log) log = std::make_unique<CsvLog>(opt.out_dir + "/log.csv");

  const double dt = sc.control_period_s;
  const auto periods = static_cast<std::int64_t>(std::llround(sc.duration_s / dt));
  const auto log_every = static_cast<std::int64_t>(std::llround(sc.log_period_s / dt));
  Progress progress(opt.progress, periods * dt);
  double e_coil = 0.0, e_driver = 0.0, e_board = 0.0, t_sunlit = 0.0;
  double max_rate = x.omega_BN_B.norm(), min_alt = 1e30, max_alt = 0.0;
  const char* mode = "none";

  for (std::int64_t k = 0; k < periods; ++k) {
    const double t = static_cast<double>(k) * dt;
    const TimeUs t_us = static_cast<TimeUs>(k) * kPeriodUs;
    const EnvSample& es = envm.evaluate(t);
    const math::Mat3d dcm_BN = math::to_dcm(x.q_BN);
    const math::Vec3d b_B = dcm_BN * es.env.b_N;

    double board_mW = 0.0;
    const DeviceTruth truth = device_truth(t, b_B, x, dcm_BN, es);
    for (auto& n : nodes) {
      n->board().update_truth(truth);
      n->poll_at(t_us);
      n->poll_at(t_us + kSlowPhaseUs);
      board_mW += n->board_power_mW();
      mode = n->mode();
    }
    const PeriodActuation act = actuation(actuators, dt, sc.actuators.dipole_scale);
    const DisturbanceTorques dist = disturbance_torques(truth_cfg, x.q_BN, es.env);
    const math::Vec3d tau_dist = dist.total_B();

    if (log && k % log_every == 0) {
      LogRow row;
      row.t_s = t;
      row.q_BN = x.q_BN;
      row.omega_BN_B = x.omega_BN_B;
      row.r_N = es.env.r_N;
      row.altitude = es.altitude;
      row.b_B = b_B;
      row.sun_B = dcm_BN * es.env.sun_N;
      row.illumination = es.env.illumination;
      row.albedo_B = dcm_BN * es.albedo_N;
      row.density = es.env.density;
      row.tau_dist_B = tau_dist;
      math::Vec3d m_avg = math::Vec3d::Zero();
      for (const auto& s : act.segments) m_avg += s.dipole_B * (s.dt_s / dt);
      row.m_B = m_avg;
      row.coil_power_mW = (act.coil_power_W + act.driver_power_W) * 1e3;
      row.board_power_mW = board_mW;
      row.mode = mode;
      log->write(row);
    }

    for (const auto& s : act.segments) {
      const math::Vec3d tau = tau_dist + magnetic_torque(s.dipole_B, b_B);
      step(x, inertia, tau, s.dt_s, sc.integrator);
    }
    e_coil += act.coil_power_W * dt;
    e_driver += act.driver_power_W * dt;
    e_board += board_mW * 1e-3 * dt;
    t_sunlit += es.env.illumination * dt;
    max_rate = std::fmax(max_rate, x.omega_BN_B.norm());
    min_alt = std::fmin(min_alt, es.altitude);
    max_alt = std::fmax(max_alt, es.altitude);

    if ((k & 1023) == 0) progress.update(t);
    if (sc.realtime_factor > 0.0 || opt.realtime_factor > 0.0) {
      const double f = opt.realtime_factor > 0.0 ? opt.realtime_factor : sc.realtime_factor;
      std::this_thread::sleep_until(wall0 + std::chrono::duration<double>((t + dt) / f));
    }
  }
  progress.update(periods * dt);
  progress.done();

  const double t_end = periods * dt;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const math::Vec3d w = x.omega_BN_B * kDeg;
  nlohmann::ordered_json j;
  j["sim_time_s"] = t_end;
  j["wall_time_s"] = wall;
  j["speed_factor"] = wall > 0.0 ? t_end / wall : 0.0;
  j["orbit_period_s"] = envm.orbit_period_s();
  j["orbits"] = envm.orbit_period_s() > 0.0 ? t_end / envm.orbit_period_s() : 0.0;
  j["final_omega_BN_B_deg_s"] = {w.x(), w.y(), w.z()};
  j["final_rate_deg_s"] = w.norm();
  j["max_rate_deg_s"] = max_rate * kDeg;
  j["final_q_BN"] = {x.q_BN.w, x.q_BN.x, x.q_BN.y, x.q_BN.z};
  j["avg_power_mW"] = t_end > 0.0 ? (e_coil + e_driver) / t_end * 1e3 : 0.0;
  j["avg_coil_power_mW"] = t_end > 0.0 ? e_coil / t_end * 1e3 : 0.0;
  j["avg_driver_power_mW"] = t_end > 0.0 ? e_driver / t_end * 1e3 : 0.0;
  j["avg_board_power_mW"] = t_end > 0.0 ? e_board / t_end * 1e3 : 0.0;
  j["sunlit_fraction"] = t_end > 0.0 ? t_sunlit / t_end : 0.0;
  j["min_altitude_km"] = min_alt * 1e-3;
  j["max_altitude_km"] = max_alt * 1e-3;
  j["final_mode"] = mode;
  nlohmann::ordered_json run;
  run["scenario"] = sc.name;
  run["file"] = sc.file;
  run["seed"] = sc.seed;
  run["boards"] = sc.boards;
  run["control_periods"] = periods;
  nlohmann::ordered_json disp = nlohmann::ordered_json::object();
  for (const auto& [k, v] : sc.dispersed) disp[k] = v;
  run["dispersed"] = disp;
  nlohmann::ordered_json fw = nlohmann::ordered_json::object();
  for (const auto& n : nodes) fw[n->name()] = {{"control_cycles", n->control_cycles()}};
  run["firmware"] = fw;
  j["run"] = run;
  if (!opt.out_dir.empty()) write_json(opt.out_dir + "/summary.json", j);
  return j;
}

}  // namespace adcs::sim
