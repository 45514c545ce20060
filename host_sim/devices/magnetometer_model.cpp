#include "host_sim/devices/magnetometer_model.hpp"

#include <algorithm>
#include <cmath>

namespace adcs::sim {

using math::Mat3d;
using math::Vec3d;

Mat3d displacement_dcm(double heading_rad, double tilt_rad) {
  // Passive rotations: v_S = R_x(tilt) R_z(heading) v_B.
  const double ch = std::cos(heading_rad), sh = std::sin(heading_rad);
  const double ct = std::cos(tilt_rad), st = std::sin(tilt_rad);
  Mat3d rz;
  rz << ch, sh, 0, -sh, ch, 0, 0, 0, 1;
  Mat3d rx;
  rx << 1, 0, 0, 0, ct, st, 0, -st, ct;
  return rx * rz;
}

MagnetometerModel::MagnetometerModel(const MagnetometerParams& p, Rng rng)
    : p_(p), m_SB_((Mat3d::Identity() + p.gain_G) * p.dcm_SB), rng_(rng) {}

void MagnetometerModel::set_params(const MagnetometerParams& p) {
  p_ = p;
  m_SB_ = (Mat3d::Identity() + p.gain_G) * p.dcm_SB;
}

Vec3d MagnetometerModel::measure(const Vec3d& b_B) {
  const double sigma = p_.noise_sigma_T > 0.0 ? p_.noise_sigma_T : b_B.norm() * std::sin(p_.noise_angle_rad);
  Vec3d m = m_SB_ * b_B + p_.bias_S;
  for (int i = 0; i < 3; ++i) {
    m[i] = std::clamp(m[i] + sigma * rng_.gauss(), -p_.range_T, p_.range_T);
  }
  return m;
}

void MagnetometerModel::measure_counts(const Vec3d& b_B, std::int16_t counts[3]) {
  const Vec3d m = measure(b_B);
  for (int i = 0; i < 3; ++i) {
    const double c = std::nearbyint(m[i] / p_.lsb_T);
    counts[i] = static_cast<std::int16_t>(std::clamp(c, -32768.0, 32767.0));
  }
}

}  // namespace adcs::sim
