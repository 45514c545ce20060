// Analytic environment for the truth-model validation tests only (the simulator proper uses
// SGP4, IGRF-14 and the sun/eclipse models): circular Kepler orbit, tilted-dipole field,
// inertially fixed Sun with a cylindrical Earth shadow, constant density.
#pragma once
#include <cmath>

#include "common/math/types.hpp"
#include "host_sim/truth/constants.hpp"
#include "host_sim/truth/environment.hpp"

namespace adcs::sim::test {

/// Circular orbit of radius a [m], inclination and RAAN [rad], argument of latitude 0 at t = 0.
struct CircularOrbit {
  double a = kEarthRadius + 630e3;  //!< [m]
  double inclination = 0.0;         //!< [rad]
  double raan = 0.0;                //!< [rad]

  double mean_motion() const { return std::sqrt(kMuEarth / (a * a * a)); }  //!< [rad/s]
  double period() const { return 2.0 * math::kPi<double> / mean_motion(); }  //!< [s]

  /// Position [m] and velocity [m/s] in N at time t [s].
  void state(double t, math::Vec3d& r_N, math::Vec3d& v_N) const {
    const double u = mean_motion() * t;
    const double cO = std::cos(raan), sO = std::sin(raan), ci = std::cos(inclination), si = std::sin(inclination);
    const math::Vec3d p(cO, sO, 0.0);                 // ascending node direction
    const math::Vec3d q(-sO * ci, cO * ci, si);       // 90° ahead in the orbit plane
    r_N = a * (std::cos(u) * p + std::sin(u) * q);
    v_N = a * mean_motion() * (-std::sin(u) * p + std::cos(u) * q);
  }
};

/// Centred tilted dipole from the IGRF-13 degree-1 coefficients for 2020.0
/// (g10 = −29404.8, g11 = −1450.9, h11 = 4652.5 nT, reference radius 6371.2 km):
/// V = a³ (g·r)/r³ with g = (g11, h11, g10), so B = a³/r³ [3 (g·r̂) r̂ − g] in ECEF.
/// ECEF is N turned by θ = ω_E t about z (Greenwich sidereal angle 0 at t = 0).
inline math::Vec3d dipole_field_N(const math::Vec3d& r_N, double t) {
  constexpr double kA = 6371.2e3;
  const math::Vec3d g_nT(-1450.9, 4652.5, -29404.8);
  const double th = kEarthRotationRate * t;
  const double c = std::cos(th), s = std::sin(th);
  const math::Vec3d r_E(c * r_N.x() + s * r_N.y(), -s * r_N.x() + c * r_N.y(), r_N.z());
  const double r = r_E.norm();
  const math::Vec3d u = r_E / r;
  const double k = (kA / r) * (kA / r) * (kA / r);
  const math::Vec3d b_E = 1e-9 * k * (3.0 * g_nT.dot(u) * u - g_nT);
  return {c * b_E.x() - s * b_E.y(), s * b_E.x() + c * b_E.y(), b_E.z()};
}

/// Cylindrical shadow: 0 behind the Earth inside the cylinder of radius R_E, else 1.
inline double cylindrical_illumination(const math::Vec3d& r_N, const math::Vec3d& sun_N) {
  const double along = r_N.dot(sun_N);
  if (along >= 0.0) {
    return 1.0;
  }
  return (r_N - along * sun_N).norm() < kEarthRadius ? 0.0 : 1.0;
}

/// Sun direction of 17 Nov 2009 (date of the AAUSAT-II TLE of seed 001 App. E), right
/// ascension ≈ 232.6°, declination ≈ −18.9° (approximate almanac values; fixed in N here).
inline math::Vec3d sun_direction_e4_N() {
  const double ra = math::deg2rad(232.6), dec = math::deg2rad(-18.9);
  return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}

/// Environment of the seed 001 App. E.4 scenario at time t.
inline Environment e4_environment(const CircularOrbit& orbit, double t, double density) {
  Environment env;
  orbit.state(t, env.r_N, env.v_N);
  env.b_N = dipole_field_N(env.r_N, t);
  env.sun_N = sun_direction_e4_N();
  env.sun_distance = kAstronomicalUnit;
  env.density = density;
  env.illumination = cylindrical_illumination(env.r_N, env.sun_N);
  return env;
}

}  // namespace adcs::sim::test
