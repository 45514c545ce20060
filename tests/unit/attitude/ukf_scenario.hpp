// Synthetic one-orbit scenario approximating seed 001 §6.3.4 / Table 6.2 for the UKF tests:
// circular 630 km orbit at 98° inclination (period ≈ 5840 s), tilted-dipole field (test
// model, not IGRF: only the direction history matters here), Sun in the orbit plane tilted by
// a 10° beta angle with a cylindrical shadow (eclipse ≈ 2100–4100 s like Fig. 6.1),
// truth attitude from host_sim/truth (RKMK4) with the seed's inertia (Table B.2), a 0.003 A m²
// permanent magnet along z_B (§6.3.4) and an unmodelled random disturbance torque, initial
// rate (0.02, 0.02, 0.02) rad/s. Sensors with the seed's noise (§6.3.3): sun 3.33° (σ 0.058
// per unit-vector axis), magnetometer 3° (0.052), gyro 0.0035 rad/s, and the Table 6.2 biases
// (5, 1, −3) µT and 0.2°/s per axis.
#pragma once
#include <cmath>
#include <random>

#include "common/math/quaternion.hpp"
#include "host_sim/truth/rigid_body.hpp"

namespace attitude_test {

using namespace adcs::math;

struct Sample {
  double t_s = 0;
  Quatd q_BN;                   // truth
  Vec3d omega_BN_B;             // truth
  Vec3d sun_N, sun_B_meas;
  Vec3d mag_N_nT, mag_B_meas_nT;
  Vec3d gyro_meas;
  Vec3d torque_known_B;         // magnet torque from the measured field (what the board knows)
  bool eclipse = false;
};

struct ScenarioOptions {
  Vec3d mag_bias_nT = Vec3d(5000, 1000, -3000);
  Vec3d gyro_bias = Vec3d::Constant(deg2rad(0.2));
  double sun_sigma = 0.058, mag_sigma = 0.052, gyro_sigma = 0.0035;
  double disturbance_Nm = 2e-8;  // per-axis white torque (unmodelled)
  unsigned seed = 1;
  Mat3d J_B = Vec3d(0.0017, 0.0022, 0.0022).asDiagonal();
  // Sensor displacement (seed Table 6.2 "1° displacement"): fixed rotation of the sensor frame
  // relative to B, applied to the true body vector before the noise (identity = none).
  Quatd sun_displacement, mag_displacement;
  // Magnetorquer dipole held by the truth [A m²] (e.g. −magnet: a pointing loop cancelling it).
  Vec3d coil_dipole_B = Vec3d::Zero();
};

class Scenario {
 public:
  explicit Scenario(const ScenarioOptions& o) : o_(o), rng_(o.seed), inertia_(o.J_B) {
    s_.q_BN = from_euler123(Vec3d(0.4, -0.3, 1.2));
    s_.omega_BN_B = Vec3d(0.02, 0.02, 0.02);
    const double beta = deg2rad(10.0);
    sun_N_ = (std::cos(beta) * e1() + std::sin(beta) * e1().cross(e2()).normalized()).normalized();
  }

  /// Measurements at the current time, then the truth advances by dt.
  Sample sample_and_advance(double dt) {
    Sample m;
    m.t_s = t_;
    m.q_BN = s_.q_BN;
    m.omega_BN_B = s_.omega_BN_B;
    const Vec3d r = r_N();
    m.sun_N = sun_N_;
    m.eclipse = r.dot(sun_N_) < 0.0 && (r - r.dot(sun_N_) * sun_N_).norm() < kRe;
    m.mag_N_nT = b_N_nT(r);
    const Vec3d b_B = rotate(s_.q_BN, m.mag_N_nT);
    m.sun_B_meas = tangential_noise(rotate(o_.sun_displacement, rotate(s_.q_BN, sun_N_)), o_.sun_sigma);
    m.mag_B_meas_nT =
        tangential_noise(rotate(o_.mag_displacement, b_B).normalized(), o_.mag_sigma) * b_B.norm() + o_.mag_bias_nT;
    m.gyro_meas = s_.omega_BN_B + o_.gyro_bias + o_.gyro_sigma * gauss3();
    const Vec3d magnet_B(0, 0, 0.003);  // [A m²]
    m.torque_known_B = magnet_B.cross(m.mag_B_meas_nT * 1e-9);
    const Vec3d torque_true = (magnet_B + o_.coil_dipole_B).cross(b_B * 1e-9) + o_.disturbance_Nm * gauss3();
    adcs::sim::step(s_, inertia_, torque_true, dt);
    t_ += dt;
    return m;
  }

 private:
  static constexpr double kRe = 6371e3, kR = 7001e3, kMu = 3.986004418e14;
  static Vec3d e1() { return Vec3d(1, 0, 0); }
  static Vec3d e2() { const double i = deg2rad(98.0); return Vec3d(0, std::cos(i), std::sin(i)); }
  Vec3d r_N() const {
    const double n = std::sqrt(kMu / (kR * kR * kR));
    const double u = deg2rad(-12.0) + n * t_;
    return kR * (std::cos(u) * e1() + std::sin(u) * e2());
  }
  Vec3d b_N_nT(const Vec3d& r) const {
    // Dipole pointing south (−z tilted 10°), rotating with the Earth; B0 = 30 000 nT.
    const double th = 7.292115e-5 * t_, tilt = deg2rad(10.0);
    const Vec3d m(std::sin(tilt) * std::cos(th), std::sin(tilt) * std::sin(th), -std::cos(tilt));
    const Vec3d rh = r.normalized();
    const double k = 30000.0 * std::pow(kRe / r.norm(), 3);
    return k * (3.0 * m.dot(rh) * rh - m);
  }
  Vec3d gauss3() { return Vec3d(g_(rng_), g_(rng_), g_(rng_)); }
  Vec3d tangential_noise(const Vec3d& u, double sigma) {
    Vec3d v = gauss3();
    v -= u * u.dot(v);
    return (u + sigma * v).normalized();
  }

  ScenarioOptions o_;
  std::mt19937 rng_;
  std::normal_distribution<double> g_{0.0, 1.0};
  adcs::sim::Inertia inertia_;
  adcs::sim::RigidBodyState s_;
  Vec3d sun_N_;
  double t_ = 0.0;
};

}  // namespace attitude_test
