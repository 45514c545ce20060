#include "estimation/sunsensor/albedo_onboard.hpp"

#include <cmath>

namespace adcs::est::sun {

using math::Vec3f;

float predict_albedo(const AlbedoConfig& cfg, const Vec3f& r_N_km, const Vec3f& sHat_N,
                     const math::Quatf& q_BN, const Vec3f* n_B, int n, float* albedo_c) {
  n = n > kAlbedoMaxSensors ? kAlbedoMaxSensors : n;
  const int rings = cfg.rings > kAlbedoMaxRings ? kAlbedoMaxRings : (cfg.rings < 1 ? 1 : cfg.rings);
  const int sectors = cfg.sectors > kAlbedoMaxSectors ? kAlbedoMaxSectors : (cfg.sectors < 1 ? 1 : cfg.sectors);
  Vec3f n_N[kAlbedoMaxSensors];
  const math::Quatf q_NB = math::conjugate(q_BN);
  for (int k = 0; k < n; ++k) {
    n_N[k] = math::rotate(q_NB, n_B[k]);  // v_N = dcm_BNᵀ v_B
    albedo_c[k] = 0.0f;
  }
  const float r = r_N_km.norm();
  const float re = cfg.earth_radius_km;
  if (!(r > re)) return 0.0f;
  const Vec3f z = r_N_km / r;  // zenith at the sub-point; the grid is around the nadir −z
  const Vec3f x = (std::fabs(z.x()) < 0.9f ? Vec3f::UnitX() : Vec3f::UnitY()).cross(z).normalized();
  const Vec3f y = z.cross(x);
  // Cells are equal steps of nadir angle η (0..η0, η0 = asin(R/r) the Earth's apparent
  // radius) and azimuth seen from the spacecraft: Eq. 4.5 is E_c = L_c ΔΩ_c with the
  // Lambertian radiance L_c = ρ_c E_sun (ŝ·n̂_c)/π and the cell's solid angle ΔΩ_c =
  // A_c (r̂_sat·n̂_c)/|r_sat|², which varies smoothly on this grid (midpoint rule).
  const float eta0 = std::asin(re / r);
  const float deta = eta0 / static_cast<float>(rings);
  const float dphi = 2.0f * math::kPi<float> / static_cast<float>(sectors);
  const float k0 = cfg.e_sun_W_m2 / math::kPi<float>;
  float total = 0.0f;
  for (int a = 0; a < rings; ++a) {
    const float e_lo = deta * static_cast<float>(a);
    const float e_mid = e_lo + 0.5f * deta;
    const float d_omega = (std::cos(e_lo) - std::cos(e_lo + deta)) * dphi;  // [sr]
    const float ce = std::cos(e_mid), se = std::sin(e_mid);
    const float disc = re * re - r * r * se * se;
    const float range = r * ce - std::sqrt(disc > 0.0f ? disc : 0.0f);  // [km] to the surface
    for (int b = 0; b < sectors; ++b) {
      const float phi = dphi * (static_cast<float>(b) + 0.5f);
      const Vec3f g = -ce * z + se * (std::cos(phi) * x + std::sin(phi) * y);  // spacecraft → cell
      const Vec3f nc = (r_N_km + range * g) / re;  // cell normal
      const float cs = nc.dot(sHat_N);
      if (cs <= 0.0f) continue;  // night side of the cap
      const float sz = nc.z();  // sin(latitude) of the cell
      const float rho = cfg.zonal ? cfg.zonal_a0 + cfg.zonal_a2 * (1.5f * sz * sz - 0.5f) : cfg.reflectivity;
      const float e_c = rho * k0 * cs * d_omega;  // seed 001 Eq. 4.5 [W/m^2]
      total += e_c;
      for (int k = 0; k < n; ++k) {
        const float p = n_N[k].dot(g);
        if (p > 0.0f) albedo_c[k] += e_c * p / cfg.e_cal_W_m2;  // seed 001 Eq. 4.6
      }
    }
  }
  return total;
}

math::Quatf align_sun(const math::Quatf& q_BN, const Vec3f& sHat_N, const Vec3f& s_meas_B) {
  const Vec3f s_pred_B = math::rotate(q_BN, sHat_N);
  // The body frame B' seeing the Sun at s_meas: v_B' = R v_B with R s_pred = s_meas; R is a
  // frame rotation, q_B'B = conjugate of the active rotation s_pred → s_meas.
  const Vec3f ax = s_pred_B.cross(s_meas_B);
  const float sn = ax.norm();
  if (sn < 1e-6f) return q_BN;
  const float ang = std::atan2(sn, s_pred_B.dot(s_meas_B));
  const math::Quatf q_BpB = math::from_axis_angle<float>(Vec3f(-ax / sn), ang);
  return math::normalized(math::compose(q_BpB, q_BN));
}

}  // namespace adcs::est::sun
