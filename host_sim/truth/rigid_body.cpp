#include "host_sim/truth/rigid_body.hpp"

#include <algorithm>
#include <cmath>

namespace adcs::sim {

using math::Quatd;
using math::Vec3d;

Vec3d angular_acceleration(const Inertia& inertia, const Vec3d& omega_BN_B, const Vec3d& torque_B) {
  return inertia.J_inv * (torque_B - omega_BN_B.cross(inertia.J * omega_BN_B));
}

int substep_count(const Inertia& inertia, const RigidBodyState& s, const Vec3d& torque_B, double dt,
                  const IntegratorSettings& settings) {
  // Bound |ω| over the step by |ω0| + |J⁻¹τ|·dt. The gyroscopic term turns ω without
  // changing energy or |H|, so it is left out (it would double the count at fast spins).
  const double w0 = s.omega_BN_B.norm();
  const double w_max = w0 + (inertia.J_inv * torque_B).norm() * std::abs(dt);
  const double n = std::ceil(w_max * std::abs(dt) / settings.max_angle_per_substep);
  if (!(n >= 1.0)) {
    return 1;  // also catches NaN
  }
  return static_cast<int>(std::min(n, static_cast<double>(settings.max_substeps)));
}

namespace {

// dexp⁻¹ for body rates, truncated after the θ² term (sufficient for 4th order, RKMK4).
Vec3d dexpinv(const Vec3d& theta, const Vec3d& omega) {
  const Vec3d c = theta.cross(omega);
  return omega + 0.5 * c + (1.0 / 12.0) * theta.cross(c);
}

void rkmk4_substep(RigidBodyState& s, const Inertia& in, const Vec3d& tau, double h) {
  const Vec3d& w0 = s.omega_BN_B;
  const Vec3d a1 = angular_acceleration(in, w0, tau);
  const Vec3d k1 = w0;  // dexpinv(0, w0)

  const Vec3d w2 = w0 + (0.5 * h) * a1;
  const Vec3d a2 = angular_acceleration(in, w2, tau);
  const Vec3d k2 = dexpinv((0.5 * h) * k1, w2);

  const Vec3d w3 = w0 + (0.5 * h) * a2;
  const Vec3d a3 = angular_acceleration(in, w3, tau);
  const Vec3d k3 = dexpinv((0.5 * h) * k2, w3);

  const Vec3d w4 = w0 + h * a3;
  const Vec3d a4 = angular_acceleration(in, w4, tau);
  const Vec3d k4 = dexpinv(h * k3, w4);

  const Vec3d theta = (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
  s.omega_BN_B = w0 + (h / 6.0) * (a1 + 2.0 * (a2 + a3) + a4);
  // q(t+h) = q(t) ⊗ exp(θ): B at t+h is B at t turned by θ (B components).
  s.q_BN = math::compose(math::from_rotation_vector(theta), s.q_BN);
}

}  // namespace

void step(RigidBodyState& s, const Inertia& inertia, const Vec3d& torque_B, double dt,
          const IntegratorSettings& settings) {
  const int n = substep_count(inertia, s, torque_B, dt, settings);
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    rkmk4_substep(s, inertia, torque_B, h);
  }
  // Renormalise without the sign flip of math::normalized() so q_BN stays continuous in time.
  const double norm = s.q_BN.norm();
  s.q_BN = Quatd(s.q_BN.w / norm, s.q_BN.x / norm, s.q_BN.y / norm, s.q_BN.z / norm);
}

void step(RigidBodyState& s, const math::Mat3d& J, const Vec3d& torque_B, double dt,
          const IntegratorSettings& settings) {
  step(s, Inertia(J), torque_B, dt, settings);
}

Vec3d angular_momentum_N(const math::Mat3d& J, const RigidBodyState& s) {
  return math::to_dcm(s.q_BN).transpose() * (J * s.omega_BN_B);
}

double rotational_energy(const math::Mat3d& J, const RigidBodyState& s) {
  return 0.5 * s.omega_BN_B.dot(J * s.omega_BN_B);
}

}  // namespace adcs::sim
