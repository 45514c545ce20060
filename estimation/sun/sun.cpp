#include "estimation/sun/sun.hpp"

#include <cmath>

#include "estimation/frames/precession_nutation.hpp"

namespace adcs::est {
namespace {

constexpr double kDeg = 1.745329251994329576923691e-2;  // [rad]

}  // namespace

SunVector sun_mod(const JulianDate& jd_tt) {
  const double t = centuries_since_j2000(jd_tt);
  // Reduce the large secular terms modulo 360 deg before adding the periodic ones.
  const double lam_m = std::fmod(280.460 + 36000.771 * t, 360.0) * kDeg;
  const double m = std::fmod(357.5291092 + 35999.05034 * t, 360.0) * kDeg;
  const double lam = lam_m + (1.914666471 * std::sin(m) + 0.019994643 * std::sin(2.0 * m)) * kDeg;
  const double r_au = 1.000140612 - 0.016708617 * std::cos(m) - 0.000139589 * std::cos(2.0 * m);
  const double eps = (23.439291 - 0.0130042 * t) * kDeg;
  SunVector s;
  s.sHat = math::Vec3d(std::cos(lam), std::cos(eps) * std::sin(lam), std::sin(eps) * std::sin(lam));
  s.dist_km = r_au * kAuKm;
  return s;
}

SunVector sun_N(const JulianDate& jd_tt) {
  SunVector s = sun_mod(jd_tt);
  s.sHat = (dcm_NM(jd_tt) * s.sHat).normalized();
  return s;
}

SunVector sun_J2000(const JulianDate& jd_tt) {
  SunVector s = sun_mod(jd_tt);
  s.sHat = (dcm_MJ_iau76(centuries_since_j2000(jd_tt)).transpose() * s.sHat).normalized();
  return s;
}

}  // namespace adcs::est
