// Onboard Earth-albedo prediction and compensation for current-type sun sensors.
//
// Geometry of seed 001 §4.4.2 Eq. 4.5–4.6 (Bhanderi): a Lambertian Earth cell that is both
// sunlit and visible reflects E_c = ρ E_sun A_c (ŝ·n̂_c)(r̂_sat·n̂_c)/(π |r_sat|²) towards the
// spacecraft and adds E_c max(0, n̂_ss·ĝ_c)/E_cal to the normalised current of a sensor with
// normal n̂_ss (ĝ_c: spacecraft → cell). Onboard reduction (ours): the 180 × 288 global
// grid of the seed becomes a polar grid on the visible Earth disc only, rings of equal
// nadir angle × sectors as seen from the spacecraft (default 4 × 8 = 32 cells), with a zonal
// reflectivity ρ(latitude) (AlbedoConfig::zonal, default) or one ρ for the whole Earth. The
// sensor normals are rotated into N with the current attitude estimate q_BN.
// Compensation: c_f ← c_f − albedo_f, then the sun-vector algorithm; "iterate once": the
// attitude estimate is turned by the smallest rotation that takes its predicted Sun onto the
// compensated measurement, the albedo is predicted again and the algorithm rerun.
#pragma once
#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"

namespace adcs::est::sun {

constexpr int kAlbedoMaxRings = 8;
constexpr int kAlbedoMaxSectors = 16;
constexpr int kAlbedoMaxSensors = 12;

struct AlbedoConfig {
  float reflectivity = 0.3f;         //!< [-] uniform ρ (annual global mean ≈ 0.3), used when !zonal
  //! Zonal reflectivity (session 4): ρ(φ) = zonal_a0 + zonal_a2 P2(sin φ) per cell, the annual
  //! mean of ECSS-E-ST-10-04C Annex F Eq. (F-1) (Knocke, Ries & Tapley 1988: a0 0.34, a2 0.29;
  //! 0.195 at the equator, 0.63 at the poles), sin φ = ẑ_N·n̂_c (the z axis of N is the
  //! Earth's axis of date). No seasonal term, no longitude: the truth keeps those.
  bool zonal = true;
  float zonal_a0 = 0.34f;            //!< [-]
  float zonal_a2 = 0.29f;            //!< [-]
  float e_sun_W_m2 = 1361.0f;        //!< [W/m^2] solar irradiance
  float e_cal_W_m2 = 1361.0f;        //!< [W/m^2] calibration irradiance of the sensors
  float earth_radius_km = 6371.0f;   //!< [km] spherical Earth
  int rings = 4;                     //!< [-] ≤ kAlbedoMaxRings
  int sectors = 8;                   //!< [-] ≤ kAlbedoMaxSectors
  //! [-] relative 1σ of the predicted albedo per sensor (ρ varies 0.1–0.8 with clouds and
  //! surface against the uniform 0.3; the polar grid and the attitude error add to it): the
  //! compensated sun vector's var_B grows by (k·a)² with a the albedo subtracted on the axis.
  float rel_sigma = 2.0f;
  //! Albedo unit-norm fix of the six-face compensated vector (albedo_pipeline.cpp): the
  //! component of the face with the most albedo (≥ fix_min_albedo) is rebuilt from the other
  //! two by the unit norm when it is ≥ fix_min_component (well conditioned).
  bool norm_fix = true;
  float fix_min_albedo = 0.01f;      //!< [-] normalised current
  float fix_min_component = 0.3f;    //!< [-]
};

/// Predicted albedo contribution to the normalised current of n sensors (normals n_B, body
/// axes) at spacecraft position r_N_km [km], unit Sun sHat_N, attitude estimate q_BN.
/// n ≤ kAlbedoMaxSensors. Returns the total Σ E_c [W/m^2] (0 on the night side).
float predict_albedo(const AlbedoConfig& cfg, const math::Vec3f& r_N_km, const math::Vec3f& sHat_N,
                     const math::Quatf& q_BN, const math::Vec3f* n_B, int n, float* albedo_c);

/// Attitude estimate turned so that its predicted Sun rotate(q_BN, sHat_N) meets s_meas_B.
math::Quatf align_sun(const math::Quatf& q_BN, const math::Vec3f& sHat_N, const math::Vec3f& s_meas_B);

}  // namespace adcs::est::sun
