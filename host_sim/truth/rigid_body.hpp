// Rigid-body attitude dynamics of the truth model (seed 001 Eq. 2.6 / App. C):
//   kinematics  dq_BN/dt = ½ q_BN ⊗ (0, ω_BN_B)          (Eq. C.11 in our convention)
//   dynamics    J ω̇ = −ω × (J ω) + τ_B                    (Euler, Eq. C.18)
//
// Integrator: 4th-order Runge–Kutta–Munthe-Kaas (RKMK4) on SO(3). ω is integrated by
// classical RK4; the attitude increment is a rotation vector θ with θ̇ = dexp⁻¹_θ(ω)
// (θ̇ = ω + ½ θ×ω + (1/12) θ×(θ×ω), Bortz 1971, truncated as RKMK4 allows), applied with
// the exact exponential. A constant rate is therefore propagated exactly and |q| = 1 by
// construction (normalised anyway). The outer step is split into n = ⌈ω_max·dt / θ_max⌉
// sub-steps, ω_max bounding |ω| over the step. The torque is held constant over the step
// (zero-order hold, as the firmware's actuation).
#pragma once
#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"

namespace adcs::sim {

struct RigidBodyState {
  math::Quatd q_BN;                                   //!< attitude of B relative to N
  math::Vec3d omega_BN_B = math::Vec3d::Zero();       //!< [rad/s] rate of B relative to N, B components
};

struct IntegratorSettings {
  double max_angle_per_substep = 0.1;  //!< [rad] rotation per sub-step that sets the sub-step count
  int max_substeps = 2000;              //!< upper bound on sub-steps per call (bounded work)
};

/// Inertia tensor with its inverse, computed once.
struct Inertia {
  math::Mat3d J = math::Mat3d::Identity();      //!< [kg m^2]
  math::Mat3d J_inv = math::Mat3d::Identity();  //!< [1/(kg m^2)]
  Inertia() = default;
  explicit Inertia(const math::Mat3d& j) : J(j), J_inv(j.inverse()) {}
};

/// Angular acceleration ω̇ = J⁻¹ (τ − ω × J ω) [rad/s²] (seed 001 Eq. C.19).
math::Vec3d angular_acceleration(const Inertia& inertia, const math::Vec3d& omega_BN_B,
                                 const math::Vec3d& torque_B);

/// Sub-step count the integrator uses for this step.
int substep_count(const Inertia& inertia, const RigidBodyState& s, const math::Vec3d& torque_B,
                  double dt, const IntegratorSettings& settings);

/// Advances s by dt [s] with torque_B [N m] held constant.
void step(RigidBodyState& s, const Inertia& inertia, const math::Vec3d& torque_B, double dt,
          const IntegratorSettings& settings = IntegratorSettings{});
/// Convenience overload (inverts J on every call).
void step(RigidBodyState& s, const math::Mat3d& J, const math::Vec3d& torque_B, double dt,
          const IntegratorSettings& settings = IntegratorSettings{});

/// Angular momentum about the CoM in N components, H_N = dcm_BNᵀ J ω [N m s].
math::Vec3d angular_momentum_N(const math::Mat3d& J, const RigidBodyState& s);
/// Rotational kinetic energy ½ ωᵀ J ω [J].
double rotational_energy(const math::Mat3d& J, const RigidBodyState& s);

}  // namespace adcs::sim
