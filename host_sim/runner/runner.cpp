#include "host_sim/runner/runner.hpp"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "can_protocol/dictionary/dictionary_gen.hpp"
#include "ground/key_file.hpp"
#include "host_sim/devices/rng.hpp"
#include "host_sim/env/environment_model.hpp"
#include "host_sim/runner/bus_node.hpp"
#include "host_sim/runner/csv_log.hpp"
#include "host_sim/runner/attitude_metrics.hpp"
#include "host_sim/runner/command_schedule.hpp"
#include "host_sim/runner/detumble_metrics.hpp"
#include "host_sim/runner/fault_injector.hpp"
#include "host_sim/runner/firmware_attitude.hpp"
#include "host_sim/runner/firmware_node.hpp"
#include "host_sim/runner/mode_metrics.hpp"
#include "host_sim/runner/pointing_metrics.hpp"
#include "host_sim/truth/disturbances.hpp"
#include "host_sim/truth/rigid_body.hpp"

namespace adcs::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr TimeUs kPeriodUs = 100000;    // firmware control period (kControlPeriodUs)
constexpr TimeUs kSlowPhaseUs = 50000;  // 1 Hz slot phase (kSlowOffsetUs)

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
  d.albedo_cells = es.albedo_cells;
  d.dcm_BN = dcm_BN;
  return d;
}

/// Everything the physics accumulates over the run.
struct Totals {
  double e_coil = 0.0, e_driver = 0.0, e_board = 0.0, t_sunlit = 0.0;  // [J], [J], [J], [s]
  double max_rate = 0.0, min_alt = 1e30, max_alt = 0.0;
  double max_coil_current_A = 0.0;
  double fw_settled_s = 0.0;     // last time the firmware's detumbled flag was false
};

/// One control period [t, t + 0.1 s): polls the boards at t, at every actuation edge of the
/// period (coils off, magnetometer window) and at the 1 Hz slot phase; integrates the rigid
/// body between those instants with the coil dipole SimActuators reports for each segment
/// and the disturbance torque of t held. The device models see the truth at each poll.
class PeriodStepper {
 public:
  PeriodStepper(const Scenario& sc, const Inertia& inertia, SimActuators& act,
                std::vector<std::unique_ptr<FirmwareNode>>& nodes)
      : sc_(sc), inertia_(inertia), act_(act), nodes_(nodes) {}

  /// Period k; m_avg, p_avg: period-average dipole [A m^2] and power [W] (coils + drivers).
  void run(std::int64_t k, RigidBodyState& x, const EnvSample& es, const math::Vec3d& tau_dist, Totals& tot,
           math::Vec3d& m_avg, double& p_avg) {
    const TimeUs t0 = static_cast<TimeUs>(k) * kPeriodUs;
    es_ = &es;
    poll_all(t0, x);
    events_.clear();
    events_.push_back(t0 + kSlowPhaseUs);
    for (const auto& n : nodes_) {
      const drivers::ActuationWindow w = n->window();
      if (!w.valid) continue;
      for (TimeUs e : {w.t_off_us, w.t_measure_us})
        if (e > t0 && e < t0 + kPeriodUs) events_.push_back(e);
    }
    std::sort(events_.begin(), events_.end());
    events_.erase(std::unique(events_.begin(), events_.end()), events_.end());
    TimeUs cur = t0;
    m_sum_ = math::Vec3d::Zero();
    e_sum_ = 0.0;
    for (TimeUs e : events_) {
      segment(cur, e, x, tau_dist, tot);
      poll_all(e, x);
      cur = e;
    }
    segment(cur, t0 + kPeriodUs, x, tau_dist, tot);
    m_avg = m_sum_ / sc_.control_period_s;
    p_avg = e_sum_ / sc_.control_period_s;
  }

 private:
  void poll_all(TimeUs t_us, const RigidBodyState& x) {
    if (nodes_.empty()) return;
    const double t = static_cast<double>(t_us) * 1e-6;
    const math::Mat3d dcm_BN = math::to_dcm(x.q_BN);
    const DeviceTruth truth = device_truth(t, dcm_BN * es_->env.b_N, x, dcm_BN, *es_);
    for (auto& n : nodes_) {
      n->board().update_truth(truth);
      n->poll_at(t_us);
    }
  }

  void segment(TimeUs a, TimeUs b, RigidBodyState& x, const math::Vec3d& tau_dist, Totals& tot) {
    const double dt = static_cast<double>(b - a) * 1e-6;
    const ActuatorOutput o = act_.evaluate(dt);
    const math::Vec3d m = o.dipole_B.cwiseProduct(sc_.actuators.dipole_scale);
    const math::Vec3d b_B = math::rotate(x.q_BN, es_->env.b_N);
    step(x, inertia_, tau_dist + magnetic_torque(m, b_B), dt, sc_.integrator);
    for (int c = 0; c < kNumCoils; ++c) {
      const auto i = static_cast<std::size_t>(c);
      tot.max_coil_current_A = std::fmax(tot.max_coil_current_A,
                                         std::fmax(std::fabs(o.current_avg_A[i]), std::fabs(o.current_end_A[i])));
    }
    tot.e_coil += o.coil_power_total_W * dt;
    tot.e_driver += o.driver_power_total_W * dt;
    m_sum_ += m * dt;
    e_sum_ += o.total_power_W * dt;
  }

  const Scenario& sc_;
  const Inertia& inertia_;
  SimActuators& act_;
  std::vector<std::unique_ptr<FirmwareNode>>& nodes_;
  const EnvSample* es_ = nullptr;
  std::vector<TimeUs> events_;
  math::Vec3d m_sum_ = math::Vec3d::Zero();
  double e_sum_ = 0.0;
};

LogRow truth_row(double t, const RigidBodyState& x, const EnvSample& es, const math::Vec3d& tau_dist) {
  const math::Mat3d dcm_BN = math::to_dcm(x.q_BN);
  LogRow row;
  row.t_s = t;
  row.q_BN = x.q_BN;
  row.omega_BN_B = x.omega_BN_B;
  row.r_N = es.env.r_N;
  row.altitude = es.altitude;
  row.b_B = dcm_BN * es.env.b_N;
  row.sun_B = dcm_BN * es.env.sun_N;
  row.illumination = es.env.illumination;
  row.albedo_B = dcm_BN * es.albedo_N;
  row.density = es.env.density;
  row.tau_dist_B = tau_dist;
  return row;
}

void firmware_columns(const FirmwareNode& n, LogRow& row) {
  const fw::DetumbleTelemetry& tm = n.telemetry();
  for (int i = 0; i < 3; ++i) {
    row.fw_b_B_nT[i] = tm.b_B_nT[i];
    row.fw_m_B_Am2[i] = tm.m_B_uAm2[i] * 1e-6;
  }
  row.fw_detumbled = tm.detumbled ? 1 : 0;
  row.mode = n.mode();
}

/// The estimate of the first board with an estimator, propagated to the row's time, its error
/// to the truth, and (in POINTING with a reference) the truth's error to the reference.
void estimate_columns(FirmwareNode& n, const fw::EstimationTask& e, LogRow& row) {
  if (e.output().valid) {
    row.est_q_BN = estimate_at(e, row.t_s);
    row.est_error_deg = kDeg * math::angle_between(row.est_q_BN, row.q_BN);
  }
  const fw::PointingTask* p = n.pointing();
  math::Quatd q_RN;
  if (p == nullptr || std::strcmp(n.mode(), "pointing") != 0 || !reference_at(*p, row.t_s, q_RN)) return;
  row.point_error_deg = kDeg * math::angle_between(row.q_BN, q_RN);
}

/// The boards on the CAN bus of RunOptions::bus (nullptr: no bus), with the key files.
std::unique_ptr<SimBus> open_bus(const RunOptions& opt, std::vector<std::unique_ptr<FirmwareNode>>& nodes,
                                 const Scenario& sc) {
  if (opt.bus.empty()) return nullptr;
  BusKeys keys;
  if (!opt.bus_key.empty()) {
    const ground::KeyFile k = ground::read_key_file(opt.bus_key);
    keys.session_id = k.id;
    std::copy(k.key.begin(), k.key.end(), keys.session.begin());
  }
  if (!opt.bus_root_key.empty()) {
    const ground::KeyFile k = ground::read_key_file(opt.bus_root_key);
    keys.has_root = true;
    std::copy(k.key.begin(), k.key.end(), keys.root.begin());
  }
  auto bus = std::make_unique<SimBus>(opt.bus, nodes, sc, keys);
  bus->step(0);
  std::printf("adcs_sim: ready bus %s dictionary=0x%08X\n", bus->describe().c_str(), dict::kDictionaryHash);
  std::fflush(stdout);
  return bus;
}

/// CPU time of the calling thread [s] (Monte Carlo runs share the process).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  std::ofstream f(path);
  f << j.dump(2) << '\n';
  if (!f) throw std::runtime_error("cannot write " + path);
}

nlohmann::ordered_json run_simulation(const Scenario& sc, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_s();
  EnvConfig env_cfg = sc.env;
  env_cfg.reflectivity.seed = derive_seed(sc.seed, 0xA1BED0);  // albedo map drawn from the scenario seed
  EnvironmentModel envm(env_cfg);
  SpacecraftConfig truth_cfg = sc.spacecraft;
  truth_cfg.inertia_B = truth_inertia(sc);
  const Inertia inertia(truth_cfg.inertia_B);
  RigidBodyState x;
  x.q_BN = sc.q_BN;
  x.omega_BN_B = sc.omega_BN_B;

  ActuatorConfig act_cfg = seed_actuator_config();
  for (double& tc : act_cfg.coil_temp_C) tc = sc.actuators.coil_temp_C;
  SimActuators actuators(act_cfg, 0.0);
  for (int axis = 0; axis < 3; ++axis)
    if (sc.actuators.axis_lost[axis])
      for (int set = 0; set < 3; ++set) actuators.set_coil_open(coil_index(axis, set), true);
  std::vector<std::unique_ptr<FirmwareNode>> nodes;
  for (const std::string& b : sc.boards) nodes.push_back(make_firmware_node(b, sc, actuators));
  PeriodStepper stepper(sc, inertia, actuators, nodes);
  FaultInjector faults(sc.faults, sc.boards);  // issue F: [[faults]] at t_s
  ModeMetrics mode_metrics;
  AttitudeMetrics attitude;  // issue G: ADCS2 estimation task vs truth
  attitude.set_truth_residual_dipole(sc.spacecraft.residual_dipole_B);
  CommandSchedule commands(sc.commands);  // issue H: [[commands]] at t_s
  PointingMetrics pointing(envm.orbit_period_s());  // issue H: true attitude vs the ADCS2 reference in POINTING
  for (auto& n : nodes)
    if (n->estimation() != nullptr)
      if (!ok(n->set_estimation(estimation_config(sc, envm)))) throw std::runtime_error("estimation: TLE refused");

  std::unique_ptr<SimBus> bus = open_bus(opt, nodes, sc);
  std::unique_ptr<CsvLog> log;
  if (!opt.out_dir.empty() && opt.write_log) log = std::make_unique<CsvLog>(opt.out_dir + "/log.csv");

  const double dt = sc.control_period_s;
  const auto periods = static_cast<std::int64_t>(std::llround(sc.duration_s / dt));
  const auto log_every = static_cast<std::int64_t>(std::llround(sc.log_period_s / dt));
  double realtime = opt.realtime_factor > 0.0 ? opt.realtime_factor : sc.realtime_factor;
  if (bus && !(realtime > 0.0)) realtime = 1.0;  // a bus session runs against the wall clock
  Progress progress(opt.progress, static_cast<double>(periods) * dt);
  Totals tot;
  tot.max_rate = x.omega_BN_B.norm();
  DetumbleMetrics detumble(sc.detumble, envm.orbit_period_s());
  double board_mW = 0.0;
  for (const auto& n : nodes) board_mW += n->board_power_mW();

  for (std::int64_t k = 0; k < periods; ++k) {
    const double t = static_cast<double>(k) * dt;
    const EnvSample& es = envm.evaluate(t);
    const math::Vec3d tau_dist = disturbance_torques(truth_cfg, x.q_BN, es.env).total_B();
    const bool log_now = log && k % log_every == 0;
    LogRow row;
    if (log_now) row = truth_row(t, x, es, tau_dist);

    const math::Vec3d omega0 = x.omega_BN_B;  // truth at t, before the period
    const math::Vec3d b0_B = math::rotate(x.q_BN, es.env.b_N);
    math::Vec3d m_avg;
    double p_avg = 0.0;
    faults.apply(static_cast<TimeUs>(k) * kPeriodUs, nodes);
    commands.apply(static_cast<TimeUs>(k) * kPeriodUs, nodes);
    stepper.run(k, x, es, tau_dist, tot, m_avg, p_avg);
    mode_metrics.update(nodes);
    detumble.update(t, dt, omega0, b0_B, p_avg,
                    nodes.empty() || std::strcmp(nodes.front()->mode(), "detumble") == 0);
    if (!nodes.empty() && !nodes.front()->telemetry().detumbled) tot.fw_settled_s = t + dt;
    FirmwareNode* est_node = nullptr;  // the first board with an estimator: metrics and log
    const fw::EstimationTask* est_task = nullptr;
    for (auto& n : nodes)
      if (const fw::EstimationTask* e = n->estimation()) {
        est_node = n.get();
        est_task = e;
        attitude.update(t + dt, x.q_BN, x.omega_BN_B, math::rotate(x.q_BN, es.env.sun_N), es.env.illumination, *e);
        pointing.update(t + dt, dt, x.q_BN, x.omega_BN_B, es.env.illumination, p_avg,
                        std::strcmp(n->mode(), "pointing") == 0, n->pointing(), e);
        break;
      }

    if (log_now) {
      row.m_B = m_avg;
      row.coil_power_mW = p_avg * 1e3;
      row.board_power_mW = board_mW;
      if (!nodes.empty()) firmware_columns(*nodes.front(), row);
      if (est_node != nullptr) estimate_columns(*est_node, *est_task, row);
      log->write(row);
    }
    tot.e_board += board_mW * 1e-3 * dt;
    tot.t_sunlit += es.env.illumination * dt;
    tot.max_rate = std::fmax(tot.max_rate, x.omega_BN_B.norm());
    tot.min_alt = std::fmin(tot.min_alt, es.altitude);
    tot.max_alt = std::fmax(tot.max_alt, es.altitude);

    if ((k & 1023) == 0) progress.update(t);
    if (realtime > 0.0) {
      const auto wall_due = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>((t + dt) / realtime));
      if (bus) {
        const TimeUs t_next = static_cast<TimeUs>(k + 1) * kPeriodUs;
        bus->step(t_next);
        bus->serve_until(wall_due, t_next);  // the boards stay at t + dt meanwhile
      } else {
        std::this_thread::sleep_until(wall_due);
      }
    }
  }
  const double t_end = static_cast<double>(periods) * dt;
  progress.update(t_end);
  progress.done();

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const math::Vec3d w = x.omega_BN_B * kDeg;
  const double per = t_end > 0.0 ? 1e3 / t_end : 0.0;
  nlohmann::ordered_json j;
  j["sim_time_s"] = t_end;
  j["wall_time_s"] = wall;
  j["speed_factor"] = wall > 0.0 ? t_end / wall : 0.0;
  j["cpu_time_s"] = thread_cpu_s() - cpu0;
  j["orbit_period_s"] = envm.orbit_period_s();
  j["orbits"] = envm.orbit_period_s() > 0.0 ? t_end / envm.orbit_period_s() : 0.0;
  j["final_omega_BN_B_deg_s"] = {w.x(), w.y(), w.z()};
  j["final_rate_deg_s"] = w.norm();
  j["max_rate_deg_s"] = tot.max_rate * kDeg;
  j["final_q_BN"] = {x.q_BN.w, x.q_BN.x, x.q_BN.y, x.q_BN.z};
  j["avg_power_mW"] = (tot.e_coil + tot.e_driver) * per;
  j["avg_coil_power_mW"] = tot.e_coil * per;
  j["avg_driver_power_mW"] = tot.e_driver * per;
  j["avg_board_power_mW"] = tot.e_board * per;
  j["sunlit_fraction"] = t_end > 0.0 ? tot.t_sunlit / t_end : 0.0;
  j["min_altitude_km"] = tot.min_alt * 1e-3;
  j["max_altitude_km"] = tot.max_alt * 1e-3;
  detumble.coil_current(tot.max_coil_current_A);
  detumble.write(j, t_end);
  if (attitude.any()) attitude.write(j);
  if (pointing.any()) pointing.write(j);
  if (!sc.commands.empty()) j["commands"] = commands.results();
  // firmware: time from which the first board's detumbled flag stayed set, null if not set
  const bool fw_done = !nodes.empty() && nodes.front()->telemetry().detumbled;
  j["fw_detumbled_time_s"] = fw_done ? nlohmann::ordered_json(tot.fw_settled_s) : nlohmann::ordered_json(nullptr);
  j["final_mode"] = nodes.empty() ? "none" : nodes.front()->mode();
  mode_metrics.write(j, nodes);  // issue F: mode_timeline, time_to_detumble_start_s, faults_detected
  nlohmann::ordered_json run;
  run["scenario"] = sc.name;
  run["file"] = sc.file;
  run["seed"] = sc.seed;
  run["boards"] = sc.boards;
  run["control_periods"] = periods;
  nlohmann::ordered_json disp = nlohmann::ordered_json::object();
  for (const auto& [key, v] : sc.dispersed) disp[key] = v;
  run["dispersed"] = disp;
  nlohmann::ordered_json fw = nlohmann::ordered_json::object();
  for (const auto& n : nodes) {
    fw[n->name()] = {{"control_cycles", n->control_cycles()},
                     {"detumbled", n->telemetry().detumbled},
                     {"mode", n->mode()}};
    ModeMetrics::write_board(fw[n->name()], *n);
  }
  run["firmware"] = fw;
  j["run"] = run;
  if (!opt.out_dir.empty()) write_json(opt.out_dir + "/summary.json", j);
  return j;
}

}  // namespace adcs::sim
