#include "host_sim/truth/disturbances.hpp"

#include <cmath>

namespace adcs::sim {

using math::Mat3d;
using math::Vec3d;

Vec3d gravity_gradient_torque(const Mat3d& J_B, const Vec3d& r_B, double mu) {
  const double r = r_B.norm();
  const Vec3d u = r_B / r;
  return (3.0 * mu / (r * r * r)) * u.cross(J_B * u);
}

Vec3d drag_torque(const FaceSet& faces, double drag_coefficient, double density, const Vec3d& v_rel_B) {
  const double speed = v_rel_B.norm();
  if (!(speed > 0.0)) {
    return Vec3d::Zero();
  }
  const Vec3d v_hat = v_rel_B / speed;
  const double q = 0.5 * drag_coefficient * density * speed * speed;  // [N/m²]
  Vec3d torque = Vec3d::Zero();
  for (const Face& f : faces) {
    const double c = f.normal_B.dot(v_hat);
    if (c > 0.0) {
      torque += f.cop_B.cross(-q * c * f.area * v_hat);
    }
  }
  return torque;
}

double solar_pressure(double sun_distance) {
  const double ratio = kAstronomicalUnit / sun_distance;
  return kSolarPressure1Au * ratio * ratio;
}

Vec3d srp_torque_optical(const FaceSet& faces, const Vec3d& sun_B, double pressure, double illumination) {
  const double p = pressure * illumination;
  Vec3d torque = Vec3d::Zero();
  for (const Face& f : faces) {
    const double c = f.normal_B.dot(sun_B);
    if (c > 0.0) {
      const Vec3d force = -p * f.area * c *
                          ((1.0 - f.c_specular) * sun_B + 2.0 * (f.c_specular * c + f.c_diffuse / 3.0) * f.normal_B);
      torque += f.cop_B.cross(force);
    }
  }
  return torque;
}

Vec3d srp_torque_crk(const FaceSet& faces, double crk, const Vec3d& sun_B, double pressure,
                     double illumination) {
  const double p = crk * pressure * illumination;
  Vec3d torque = Vec3d::Zero();
  for (const Face& f : faces) {
    const double c = f.normal_B.dot(sun_B);
    if (c > 0.0) {
      torque += f.cop_B.cross(-p * f.area * c * sun_B);
    }
  }
  return torque;
}

Vec3d magnetic_torque(const Vec3d& m_B, const Vec3d& b_B) { return m_B.cross(b_B); }

Vec3d atmosphere_relative_velocity_N(const Vec3d& r_N, const Vec3d& v_N, bool corotating) {
  if (!corotating) {
    return v_N;
  }
  return v_N - Vec3d(0.0, 0.0, kEarthRotationRate).cross(r_N);
}

DisturbanceTorques disturbance_torques(const SpacecraftConfig& config, const math::Quatd& q_BN,
                                       const Environment& env) {
  const Mat3d dcm_BN = math::to_dcm(q_BN);
  DisturbanceTorques t;
  t.gravity_gradient_B = gravity_gradient_torque(config.inertia_B, dcm_BN * env.r_N);
  const Vec3d v_rel_N = atmosphere_relative_velocity_N(env.r_N, env.v_N, config.atmosphere_corotates);
  t.drag_B = drag_torque(config.faces, config.drag_coefficient, env.density, dcm_BN * v_rel_N);
  if (env.illumination > 0.0) {
    const Vec3d sun_B = dcm_BN * env.sun_N.normalized();
    const double p = solar_pressure(env.sun_distance);
    t.radiation_B = config.srp_model == SrpModel::kSeedCrk
                        ? srp_torque_crk(config.faces, config.srp_crk, sun_B, p, env.illumination)
                        : srp_torque_optical(config.faces, sun_B, p, env.illumination);
  }
  t.magnetic_B = magnetic_torque(config.fixed_dipole_B(), dcm_BN * env.b_N);
  return t;
}

}  // namespace adcs::sim
