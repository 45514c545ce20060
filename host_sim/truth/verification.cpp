#include "host_sim/truth/verification.hpp"

#include <algorithm>
#include <cmath>

#include "host_sim/truth/spacecraft_config.hpp"

namespace adcs::sim {

using math::Vec3d;

TorqueFreeResult run_torque_free(const math::Mat3d& J_B, const Vec3d& omega0_B, double duration, double dt,
                                 const IntegratorSettings& settings) {
  const Inertia inertia(J_B);
  RigidBodyState s;
  s.omega_BN_B = omega0_B;
  const Vec3d h0 = angular_momentum_N(J_B, s);
  const double e0 = rotational_energy(J_B, s);
  TorqueFreeResult r;
  r.steps = std::lround(duration / dt);
  for (long k = 0; k < r.steps; ++k) {
    r.substeps += substep_count(inertia, s, Vec3d::Zero(), dt, settings);
    step(s, inertia, Vec3d::Zero(), dt, settings);
    r.max_momentum_error = std::max(r.max_momentum_error, (angular_momentum_N(J_B, s) - h0).norm() / h0.norm());
    r.max_energy_error = std::max(r.max_energy_error, std::abs(rotational_energy(J_B, s) - e0) / e0);
  }
  return r;
}

namespace {
Vec3d rate_dps(double dps) { return Vec3d(1.0, -2.0, 3.0).normalized() * math::deg2rad(dps); }
}  // namespace

TorqueFreeResult verify_torque_free_10dps_10_orbits() {
  return run_torque_free(aausat3_config().inertia_B, rate_dps(10.0), 58400.0);
}

TorqueFreeResult verify_torque_free_720dps_1_day() {
  return run_torque_free(aausat3_config().inertia_B, rate_dps(720.0), 86400.0);
}

}  // namespace adcs::sim
