#include "host_sim/env/orbit.hpp"

#include <cmath>
#include <stdexcept>

namespace adcs::sim {
namespace {
constexpr double kMu = 3.986004418e14;  // [m^3/s^2] WGS-84 (EGM-96 GM)
constexpr double kRe = 6378137.0;       // [m] WGS-84 a
constexpr double kJ2 = 1.08262668e-3;   // [-] EGM-96 C20 unnormalised (Vallado Table D-1)
}  // namespace

est::Tle parse_tle_or_throw(const std::string& line1, const std::string& line2) {
  est::Tle tle;
  const est::TleParseResult r = est::parse_tle(line1.c_str(), line2.c_str(), tle);
  if (!r.ok()) {
    throw std::invalid_argument(std::string("bad TLE: ") + r.field_name() + ": " + r.reason);
  }
  return tle;
}

Sgp4Orbit::Sgp4Orbit(const est::Tle& tle, double start_minus_epoch_s)
    : offset_s_(start_minus_epoch_s) {
  const est::Sgp4Error e = sgp4_.init(tle);
  if (e != est::Sgp4Error::None) {
    throw std::runtime_error(std::string("SGP4 init: ") + est::to_string(e));
  }
}

OrbitState Sgp4Orbit::at(double t_s) {
  math::Vec3d r_km, v_km_s;
  const est::Sgp4Error e = sgp4_.propagate((t_s + offset_s_) / 60.0, r_km, v_km_s);
  if (e != est::Sgp4Error::None) {
    throw std::runtime_error(std::string("SGP4 at t = ") + std::to_string(t_s) + " s: " +
                             est::to_string(e));
  }
  return {r_km * 1e3, v_km_s * 1e3};
}

J2Orbit::J2Orbit(const OrbitState& initial, double max_step_s) : s_(initial), max_step_(max_step_s) {}

math::Vec3d J2Orbit::acceleration(const math::Vec3d& r) {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  const double z2 = r.z() * r.z() / r2;
  const double k = 1.5 * kJ2 * kRe * kRe / r2;
  const double c = -kMu / (r2 * rn);
  return {c * r.x() * (1.0 + k * (1.0 - 5.0 * z2)), c * r.y() * (1.0 + k * (1.0 - 5.0 * z2)),
          c * r.z() * (1.0 + k * (3.0 - 5.0 * z2))};
}

void J2Orbit::rk4(double h) {
  const math::Vec3d r0 = s_.r_N, v0 = s_.v_N;
  const math::Vec3d a1 = acceleration(r0);
  const math::Vec3d r2 = r0 + 0.5 * h * v0, v2 = v0 + 0.5 * h * a1;
  const math::Vec3d a2 = acceleration(r2);
  const math::Vec3d r3 = r0 + 0.5 * h * v2, v3 = v0 + 0.5 * h * a2;
  const math::Vec3d a3 = acceleration(r3);
  const math::Vec3d r4 = r0 + h * v3, v4 = v0 + h * a3;
  const math::Vec3d a4 = acceleration(r4);
  s_.r_N = r0 + h / 6.0 * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
  s_.v_N = v0 + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

OrbitState J2Orbit::at(double t_s) {
  if (t_s < t_) {
    throw std::logic_error("J2Orbit::at: time went backwards");
  }
  while (t_s - t_ > 1e-12) {
    const double h = std::fmin(max_step_, t_s - t_);
    rk4(h);
    t_ += h;
  }
  t_ = t_s;
  return s_;
}

double tle_period_s(const est::Sgp4& sgp4) { return 2.0 * M_PI / sgp4.mean_motion_rad_min() * 60.0; }

std::unique_ptr<OrbitModel> make_orbit(OrbitKind kind, const est::Tle& tle,
                                       double start_minus_epoch_s) {
  auto sgp4 = std::make_unique<Sgp4Orbit>(tle, start_minus_epoch_s);
  if (kind == OrbitKind::kSgp4) {
    return sgp4;
  }
  return std::make_unique<J2Orbit>(sgp4->at(0.0));
}

}  // namespace adcs::sim
