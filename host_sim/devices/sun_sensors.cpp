#include "host_sim/devices/sun_sensors.hpp"

#include <algorithm>
#include <cmath>

namespace adcs::sim {

using math::Vec3d;

std::array<Vec3d, kTiltedCells> tilted_cell_normals(double i) {
  const double c = std::cos(i), s = std::sin(i);
  return {Vec3d(c, 0, s),  Vec3d(c, 0, -s),  Vec3d(s, c, 0),   Vec3d(-s, c, 0),
          Vec3d(0, s, c),  Vec3d(0, -s, c),  Vec3d(-c, 0, s),  Vec3d(-c, 0, -s),
          Vec3d(s, -c, 0), Vec3d(-s, -c, 0), Vec3d(0, s, -c),  Vec3d(0, -s, -c)};
}

int tilted_cell_face(int k) {
  // n1,n2 +x; n3,n4 +y; n5,n6 +z; n7,n8 −x; n9,n10 −y; n11,n12 −z
  static constexpr int kFace[kTiltedCells] = {0, 0, 2, 2, 4, 4, 1, 1, 3, 3, 5, 5};
  return kFace[k];
}

double sensor_current(const CurrentSensorParams& p, const Vec3d& n, const DeviceTruth& truth, double t_C) {
  const double c_sun = n.dot(truth.sHat_B);
  const double direct = c_sun >= std::cos(p.cutoff_rad) ? truth.sun_irradiance * c_sun : 0.0;
  const double alb = albedo_on(truth, n);  // Σ_c E_c cos⁺α_c (one term: the "face" model)
  const double i = p.i_max_A * (direct + alb) / p.e_cal_W_m2;
  return i * (1.0 + p.di_dT_A_K / p.i_max_A * (t_C - p.t_ref_C)) + p.i_dark_A;
}

PanelReading panel_operating_point(const PanelParams& p, double cos_eff, double t_C) {
  PanelReading r;
  if (cos_eff <= 1e-6) return r;  // dark: no voltage, no current
  const double dT = t_C - p.t_ref_C;
  const double isc = p.isc0_A * cos_eff + p.disc_dT_A_K * dT;        // Eq. 1 (+ temperature)
  const double voc = p.voc0_V + p.v_t_V * std::log(cos_eff) + p.dvoc_dT_V_K * dT;  // Eq. 2
  if (isc <= 0.0 || voc <= 0.0) return r;
  // seed 000 §2.2 c1, c2 from the maximum-power point
  const double c2 = (p.vmpp_V / p.voc0_V - 1.0) / std::log(1.0 - p.impp_A / p.isc0_A);
  const double c1 = (1.0 - p.impp_A / p.isc0_A) * std::exp(-p.vmpp_V / (c2 * p.voc0_V));
  if (voc <= p.v_bus_V) {  // diode blocks: open circuit
    r.voltage_V = voc;
    return r;
  }
  r.voltage_V = p.v_bus_V;
  r.current_A = std::max(0.0, isc * (1.0 - c1 * (std::exp(p.v_bus_V / (c2 * voc)) - 1.0)));
  return r;
}

SunSensors::SunSensors(const SunSensorParams& p, Rng rng)
    : p_(p), rng_(rng), normals_(tilted_cell_normals(p.tilt_rad)) {}

double SunSensors::photodiode_current_A(int face) {
  const double t = thermal_.temperature_C(face);
  return sensor_current(p_.photodiode, face_normal(face), truth_, t) + p_.photodiode.sigma_A * rng_.gauss();
}

double SunSensors::cell_current_A(int k) {
  const double t = thermal_.temperature_C(tilted_cell_face(k));
  return sensor_current(p_.cell, normals_[static_cast<std::size_t>(k)], truth_, t) + p_.cell.sigma_A * rng_.gauss();
}

PanelReading SunSensors::panel(int face) {
  const Vec3d n = face_normal(face);
  const double c = std::max(0.0, n.dot(truth_.sHat_B));
  const double e = (truth_.sun_irradiance * c + albedo_on(truth_, n)) / p_.panel.e_cal_W_m2;
  PanelReading r = panel_operating_point(p_.panel, e, thermal_.temperature_C(face));
  if (r.voltage_V > 0.0) r.voltage_V += p_.panel.sigma_V * rng_.gauss();
  if (r.current_A > 0.0) r.current_A += p_.panel.sigma_A * rng_.gauss();
  return r;
}

double SunSensors::measured_temperature_C(int face) {
  return thermal_.temperature_C(face) + p_.temp_sigma_C * rng_.gauss();
}

}  // namespace adcs::sim
