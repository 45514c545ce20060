// Environmental disturbance torques (seed 001 §2.5, App. D). All torques are about the CoM
// in B components [N m]; each model is a separate function of B-frame inputs.
#pragma once
#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"
#include "host_sim/truth/constants.hpp"
#include "host_sim/truth/environment.hpp"
#include "host_sim/truth/spacecraft_config.hpp"

namespace adcs::sim {

/// Gravity gradient, seed 001 Eq. (2.11): τ = 3μ/|r|³ · r̂_B × (J r̂_B).
/// r_B: CoM position relative to the Earth's centre in B components [m].
math::Vec3d gravity_gradient_torque(const math::Mat3d& J_B, const math::Vec3d& r_B,
                                    double mu = kMuEarth);

/// Aerodynamic drag summed over faces, seed 001 Eq. (2.12) and (2.14): a face with
/// n̂·v̂ > 0 feels F = −½ C_a ρ |v|² (n̂·v̂) A v̂ at its CoP. v_rel_B is the velocity of the
/// spacecraft relative to the atmosphere [m/s], density [kg/m³].
math::Vec3d drag_torque(const FaceSet& faces, double drag_coefficient, double density,
                        const math::Vec3d& v_rel_B);

/// Solar radiation pressure [N/m²] at a Sun distance [m]: P = (F_solar/c)(1 AU/d)².
double solar_pressure(double sun_distance);

/// Radiation torque, per face, absorbed/specular/diffuse model (seed 001 Eq. 2.15–2.20):
/// for cos θ = n̂·ŝ > 0, F = −P A cos θ [(1 − C_rs) ŝ + 2 (C_rs cos θ + C_rd/3) n̂].
/// sun_B: unit vector spacecraft→Sun; illumination in [0, 1] scales the force.
math::Vec3d srp_torque_optical(const FaceSet& faces, const math::Vec3d& sun_B, double pressure,
                               double illumination);

/// Radiation torque with the seed's simplified model (Eq. 2.21, App. D.4), per face:
/// F = −C_rk P A cos θ ŝ for lit faces.
math::Vec3d srp_torque_crk(const FaceSet& faces, double crk, const math::Vec3d& sun_B,
                           double pressure, double illumination);

/// Magnetic dipole torque, seed 001 Eq. (2.23)/(3.4): τ = m_B × b_B. m [A m²], b [T].
math::Vec3d magnetic_torque(const math::Vec3d& m_B, const math::Vec3d& b_B);

/// Velocity relative to the atmosphere, inertial components: v − ω_E ẑ × r when the
/// atmosphere co-rotates with the Earth, else v.
math::Vec3d atmosphere_relative_velocity_N(const math::Vec3d& r_N, const math::Vec3d& v_N,
                                           bool corotating);

/// Individual disturbance torques at one instant [N m, B].
struct DisturbanceTorques {
  math::Vec3d gravity_gradient_B = math::Vec3d::Zero();
  math::Vec3d drag_B = math::Vec3d::Zero();
  math::Vec3d radiation_B = math::Vec3d::Zero();
  math::Vec3d magnetic_B = math::Vec3d::Zero();  //!< fixed dipoles (residual + permanent magnet) only
  math::Vec3d total_B() const { return gravity_gradient_B + drag_B + radiation_B + magnetic_B; }
};

/// All disturbance torques for attitude q_BN in environment env.
DisturbanceTorques disturbance_torques(const SpacecraftConfig& config, const math::Quatd& q_BN,
                                       const Environment& env);

}  // namespace adcs::sim
