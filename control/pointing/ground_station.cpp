#include "control/pointing/ground_station.hpp"

#include <cmath>

#include "control/pointing/triad.hpp"
#include "estimation/frames/ecef.hpp"
#include "estimation/frames/geodetic.hpp"

namespace adcs::control::pointing {

GroundSite GroundSite::aalborg(float mask_deg) {
  return GroundSite{math::deg2rad(57.05F), math::deg2rad(9.92F), 0.0F, math::deg2rad(mask_deg)};
}

GroundSite GroundSite::nuuk(float mask_deg) {
  return GroundSite{math::deg2rad(64.18F), math::deg2rad(-51.72F), 0.0F, math::deg2rad(mask_deg)};
}

Status GroundStationReference::configure(const GroundSite& site) {
  const float half_pi = 0.5F * math::kPi<float>;
  if (!(std::abs(site.lat_rad) <= half_pi) || !std::isfinite(site.lon_rad) ||
      !(std::abs(site.alt_m) < 1.0e5F) || !(site.mask_rad >= -half_pi && site.mask_rad < half_pi)) {
    return Status::InvalidArgument;
  }
  site_ = site;
  est::Geodetic<float> g;
  g.lat = site.lat_rad;
  g.lon = site.lon_rad;
  g.alt = site.alt_m;
  r_site_E_km_ = est::ecef_from_geodetic(g) * 1.0e-3F;
  const float cl = std::cos(site.lat_rad);
  up_E_ = Vec3f(cl * std::cos(site.lon_rad), cl * std::sin(site.lon_rad), std::sin(site.lat_rad));
  configured_ = true;
  return Status::Ok;
}

float GroundStationReference::elevation_rad(const Vec3f& r_N_km, float gmst_rad) const {
  const Vec3f d_E = est::r_E_from_N(r_N_km, gmst_rad) - r_site_E_km_;  // site -> satellite
  const float n = d_E.norm();
  if (!(n > 0.0F)) {
    return 0.5F * math::kPi<float>;
  }
  float s = up_E_.dot(d_E) / n;
  s = s > 1.0F ? 1.0F : (s < -1.0F ? -1.0F : s);
  return std::asin(s);
}

bool GroundStationReference::frame(const Vec3f& r, const Vec3f& v, float gmst,
                                   Reference& ref) const {
  const Mat3f dcm_NE = est::dcm_EN(gmst).transpose();
  const Vec3f r_site_N = dcm_NE * r_site_E_km_;
  const Vec3f v_site_N = Vec3f(0.0F, 0.0F, est::kOmegaEarth<float>).cross(r_site_N);
  Triad e, e_dot;
  if (!make_triad(r_site_N - r, v_site_N - v, v, two_body_accel(r), e, e_dot)) {
    return false;
  }
  ref.q_RN = math::from_dcm(dcm_from_triad(e));
  ref.omega_RN_R = omega_from_triad(e, e_dot);
  return true;
}

StampedReference GroundStationReference::evaluate(const NavInput& nav, float min_elevation_rad) const {
  StampedReference out;
  out.t_us = nav.t_us;
  if (!configured_ || !nav.valid) {
    return out;
  }
  out.value.elevation_rad = elevation_rad(nav.r_N_km, nav.gmst_rad);
  if (!(out.value.elevation_rad >= min_elevation_rad)) {
    return out;
  }
  const Vec3f& r = nav.r_N_km;
  const Vec3f& v = nav.v_N_km_s;
  if (!frame(r, v, nav.gmst_rad, out.value)) {
    return out;
  }
  // ω̇ by a central difference (second-order Taylor propagation of r, v and GMST).
  const float h = kOmegaDotStep_s;
  const Vec3f a = two_body_accel(r);
  const float dg = est::kOmegaEarth<float> * h;
  Reference plus, minus;
  const bool ok_p = frame(r + h * v + 0.5F * h * h * a, v + h * a, nav.gmst_rad + dg, plus);
  const bool ok_m = frame(r - h * v + 0.5F * h * h * a, v - h * a, nav.gmst_rad - dg, minus);
  if (ok_p && ok_m) {
    out.value.omega_dot_RN_R = (plus.omega_RN_R - minus.omega_RN_R) / (2.0F * h);
  }
  out.valid = true;
  return out;
}

}  // namespace adcs::control::pointing
